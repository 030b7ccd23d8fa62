// Recursive-descent parser for expression text (grammar in parser.h).

#include "ergon/expr/parser.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <utility>

#include "node_alloc.h"

namespace ergon::expr {

namespace {

// The parser's recursion is one group of frames per level of nesting, so kMaxNesting bounds
// its stack; the walks over trees (printing, evaluation, differentiation, rewriting) keep
// their own stacks on the heap and take trees of any depth.
constexpr int kMaxNesting = kMaxExpressionNesting;
constexpr int kMaxTreeDepth = kMaxExpressionDepth;

// The known functions and how many arguments each takes.
struct FunctionInfo {
  const char* name;
  Op op;
  int arity;
};

constexpr FunctionInfo kFunctions[] = {
    {"sin", Op::Sin, 1},   {"cos", Op::Cos, 1},   {"tan", Op::Tan, 1},   {"asin", Op::Asin, 1},
    {"acos", Op::Acos, 1}, {"atan", Op::Atan, 1}, {"exp", Op::Exp, 1},   {"log", Op::Log, 1},
    {"sqrt", Op::Sqrt, 1}, {"abs", Op::Abs, 1},   {"sign", Op::Sign, 1}, {"atan2", Op::Atan2, 2},
    {"min", Op::Min, 2},   {"max", Op::Max, 2},   {"if", Op::If, 3},
};

// Functions of vectors and matrices, kept as Op::Call nodes by name for expandMatrix
// (matrix_expression.h).
constexpr FunctionInfo kMatrixFunctions[] = {
    {"transpose", Op::Call, 1}, {"skew", Op::Call, 1}, {"cross", Op::Call, 2},
    {"dot", Op::Call, 2},       {"norm", Op::Call, 1}, {"identity", Op::Call, 1},
};

// Functions of time written with comparisons of t (see Parser::timeFunction); Op::Time marks
// them.
constexpr FunctionInfo kTimeFunctions[] = {
    {"step", Op::Time, 1},
    {"pulse", Op::Time, 2},
    {"ramp", Op::Time, 1},
};

bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isNameChar(char c) {
  return isNameStart(c) || (c >= '0' && c <= '9');
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// A character as it should appear in a message: printable ASCII as is, others as \xNN.
std::string describeChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string(1, c);
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(u));
  return buf;
}

}  // namespace

// A window of the text around the position, control characters written as \xNN so that the
// message stays on one line.
std::string excerpt(std::string_view text, int position) {
  size_t first = 0, last = text.size();
  if (text.size() > kMaxQuotedLength) {
    // kMaxQuotedLength bytes centred on the position, moved inside the text.
    const size_t at = position < 0 ? 0 : std::min(static_cast<size_t>(position), text.size());
    first = std::min(at > kMaxQuotedLength / 2 ? at - kMaxQuotedLength / 2 : 0,
                     text.size() - kMaxQuotedLength);
    last = first + kMaxQuotedLength;
    // Whole UTF-8 sequences only: neither end of the window on a continuation byte.
    auto continuation = [&](size_t i) {
      return i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80;
    };
    while (first < last && continuation(first))
      ++first;
    while (last > first && continuation(last))
      --last;
  }
  std::string out;
  out.reserve(last - first + 6);
  if (first > 0) out += "...";
  for (size_t i = first; i < last; ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x20 || u == 0x7f)
      out += describeChar(text[i]);
    else
      out += text[i];
  }
  if (last < text.size()) out += "...";
  return out;
}

namespace {

// For a well-formed number that does not fit a double: true when it is too small (rather
// than too large), judged by the decimal exponent of its leading digit.
bool underflows(std::string_view number) {
  long long magnitude = 0;  // decimal exponent of the leading nonzero digit, plus one
  size_t i = 0;
  bool seenNonzero = false;
  for (; i < number.size() && isDigit(number[i]); ++i) {
    if (number[i] != '0') seenNonzero = true;
    if (seenNonzero) ++magnitude;
  }
  if (i < number.size() && number[i] == '.') {
    for (++i; i < number.size() && isDigit(number[i]); ++i) {
      if (seenNonzero) break;
      if (number[i] != '0')
        seenNonzero = true;
      else
        --magnitude;
    }
    while (i < number.size() && isDigit(number[i]))
      ++i;
  }
  if (i < number.size() && (number[i] == 'e' || number[i] == 'E')) {
    ++i;
    const bool negative = i < number.size() && number[i] == '-';
    if (i < number.size() && (number[i] == '-' || number[i] == '+')) ++i;
    long long exponent = 0;
    for (; i < number.size(); ++i)
      exponent = std::min(exponent * 10 + (number[i] - '0'), 1LL << 40);
    magnitude += negative ? -exponent : exponent;
  }
  return magnitude < 0;
}

// A parsed subtree with its depth.
struct Parsed {
  ExprPtr node;
  int depth = 1;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  // Whole text: one expression and nothing after it.
  ExprPtr parseAll() {
    skipSpace();
    if (atEnd()) throw ParseError(0, "empty expression");
    Parsed result = parseExpr();
    skipSpace();
    if (!atEnd()) {
      if (isComparison()) throw ParseError(pos_, "comparisons cannot be chained; use '&&'");
      if (peek() == ')') throw ParseError(pos_, "unmatched ')'");
      throw unexpected();
    }
    return result.node;
  }

 private:
  // Nesting guard: counts recursion into parentheses, call arguments, prefix operators and
  // exponents, each of which is one level.
  struct DepthGuard {
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.nesting_ > kMaxNesting)
        throw ParseError(p_.pos_, "expression nested too deeply (more than " +
                                      std::to_string(kMaxNesting) + " levels)");
    }
    ~DepthGuard() { --p_.nesting_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& p_;
  };

  // Low-level scanning.
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  int here() const { return static_cast<int>(pos_); }
  void skipSpace() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r' ||
                        peek() == '\f' || peek() == '\v'))
      ++pos_;
  }
  bool accept(std::string_view token) {
    skipSpace();
    if (text_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }
  bool isComparison() const {
    const char c = peek();
    return c == '<' || c == '>' || (c == '=' && peek(1) == '=') || (c == '!' && peek(1) == '=');
  }
  ParseError unexpected() const {
    if (atEnd()) return ParseError(here(), "unexpected end of expression");
    return ParseError(here(), "unexpected character '" + describeChar(peek()) + "'");
  }

  // Node construction with position and depth bookkeeping.
  Parsed makeNode(Op op, int position, std::vector<Parsed> operands, std::string name = {}) {
    auto n = detail::newNode();
    n->op = op;
    n->name = std::move(name);
    n->position = position;
    return withOperands(n, position, std::move(operands));
  }

  // The node `n` over `operands`, refused when the tree grows too deep.
  Parsed withOperands(detail::NewNode& n, int position, std::vector<Parsed> operands) {
    int depth = 0;
    for (auto& operand : operands) {
      depth = std::max(depth, operand.depth);
      n->args.push_back(std::move(operand.node));
    }
    if (depth + 1 > kMaxTreeDepth)
      throw ParseError(position, "expression too long: more than " + std::to_string(kMaxTreeDepth) +
                                     " nested operators");
    return {n, depth + 1};
  }

  // expr := or
  Parsed parseExpr() {
    DepthGuard guard(*this);
    return parseOr();
  }

  // or := and ('||' and)*
  Parsed parseOr() {
    Parsed left = parseAnd();
    for (;;) {
      skipSpace();
      const int at = here();
      if (!accept("||")) return left;
      Parsed right = parseAnd();
      left = makeNode(Op::Or, at, {std::move(left), std::move(right)});
    }
  }

  // and := cmp ('&&' cmp)*
  Parsed parseAnd() {
    Parsed left = parseCmp();
    for (;;) {
      skipSpace();
      const int at = here();
      if (!accept("&&")) return left;
      Parsed right = parseCmp();
      left = makeNode(Op::And, at, {std::move(left), std::move(right)});
    }
  }

  // cmp := sum (op sum)?
  Parsed parseCmp() {
    Parsed left = parseSum();
    skipSpace();
    const int at = here();
    Op op;
    if (accept("<="))
      op = Op::Le;
    else if (accept(">="))
      op = Op::Ge;
    else if (accept("=="))
      op = Op::Eq;
    else if (accept("!="))
      op = Op::Ne;
    else if (accept("<"))
      op = Op::Lt;
    else if (accept(">"))
      op = Op::Gt;
    else
      return left;
    Parsed right = parseSum();
    return makeNode(op, at, {std::move(left), std::move(right)});
  }

  // sum := prod (('+'|'-') prod)*
  Parsed parseSum() {
    Parsed left = parseProd();
    for (;;) {
      skipSpace();
      const int at = here();
      Op op;
      if (accept("+"))
        op = Op::Add;
      else if (accept("-"))
        op = Op::Sub;
      else
        return left;
      Parsed right = parseProd();
      left = makeNode(op, at, {std::move(left), std::move(right)});
    }
  }

  // prod := unary (('*'|'/') unary)*
  Parsed parseProd() {
    Parsed left = parseUnary();
    for (;;) {
      skipSpace();
      const int at = here();
      Op op;
      if (accept("*"))
        op = Op::Mul;
      else if (accept("/"))
        op = Op::Div;
      else
        return left;
      Parsed right = parseUnary();
      left = makeNode(op, at, {std::move(left), std::move(right)});
    }
  }

  // unary := ('-'|'+'|'!') unary | power
  Parsed parseUnary() {
    skipSpace();
    const int at = here();
    if (peek() == '!' && peek(1) != '=') {
      ++pos_;
      DepthGuard guard(*this);
      return makeNode(Op::Not, at, {parseUnary()});
    }
    if (accept("-")) {
      DepthGuard guard(*this);
      return makeNode(Op::Neg, at, {parseUnary()});
    }
    if (accept("+")) {
      DepthGuard guard(*this);
      return parseUnary();
    }
    return parsePower();
  }

  // power := atom ('^' unary)?
  Parsed parsePower() {
    Parsed base = parseAtom();
    skipSpace();
    const int at = here();
    if (!accept("^")) return base;
    DepthGuard guard(*this);
    Parsed exponent = parseUnary();
    return makeNode(Op::Pow, at, {std::move(base), std::move(exponent)});
  }

  // atom := number | name ('[' integer ']')? | name '(' args ')' | '(' expr ')' | literal
  Parsed parseAtom() {
    skipSpace();
    if (atEnd()) throw unexpected();
    const char c = peek();
    if (isDigit(c) || (c == '.' && isDigit(peek(1)))) return parseNumber();
    if (isNameStart(c)) return parseNameOrCall();
    if (c == '[') return parseLiteral();
    if (c == '(') {
      const int open = here();
      ++pos_;
      Parsed inner = parseExpr();
      expectClose(open);
      return inner;
    }
    throw unexpected();
  }

  // literal := '[' expr (',' expr)* ']' | '[' row (',' row)* ']': a vector, or a matrix
  // whose rows all have as many entries as the first (parser.h, namespace literal).
  Parsed parseLiteral() {
    const int open = here();
    DepthGuard guard(*this);
    ++pos_;  // '['
    skipSpace();
    if (peek() != '[') return parseEntries(open, 0, nullptr);
    std::vector<Parsed> rows;
    std::vector<int> starts;
    int columns = 0;
    for (;;) {
      skipSpace();
      const int start = here();
      const std::string row = "row " + std::to_string(rows.size() + 1);
      if (peek() != '[')
        throw ParseError(start, "expected '[' to start " + row +
                                    ": a matrix is a list of rows, as in [[a, b], [c, d]]");
      DepthGuard rowGuard(*this);
      ++pos_;  // '['
      int count = 0;
      rows.push_back(parseEntries(start, static_cast<int>(rows.size()) + 1, &count));
      starts.push_back(start);
      if (rows.size() == 1)
        columns = count;
      else if (count != columns)
        throw ParseError(
            start, row + " has " + entriesText(count) + ", row 1 has " + std::to_string(columns));
      if (!endOfListItem(open, row)) break;
    }
    return chain(std::move(rows), starts, literal::kMatrix, literal::kRows, 0);
  }

  // The entries of a list whose '[' at `open` has been read, up to and with its ']': a
  // vector literal (`row` 0) or row `row` of a matrix; `count` receives how many there are.
  Parsed parseEntries(int open, int row, int* count) {
    std::vector<Parsed> entries;
    std::vector<int> starts;
    const std::string list = row == 0 ? std::string("the vector") : "row " + std::to_string(row);
    skipSpace();
    if (peek() == ']')
      throw ParseError(here(), row == 0 ? "empty vector literal: write its entries, as in [a, b, c]"
                                        : list + " is empty");
    for (;;) {
      skipSpace();
      const int start = here();
      const std::string entry = "entry " + std::to_string(entries.size() + 1);
      if (peek() == '[') {
        if (row != 0)
          throw ParseError(start, entry + " of " + list +
                                      " is a list: a literal is a vector [a, b] or a matrix of "
                                      "rows [[a, b], [c, d]], nested no deeper");
        throw ParseError(start, entry +
                                    " is a list but entry 1 is not: a matrix is a list of "
                                    "rows, as in [[a, b], [c, d]]");
      }
      entries.push_back(parseExpr());
      starts.push_back(start);
      if (!endOfListItem(open, entry)) break;
    }
    if (count) *count = static_cast<int>(entries.size());
    return chain(std::move(entries), starts, literal::kVector, literal::kEntries, row);
  }

  // After an item of a list opened at `open`: true after a ',' (another item follows), false
  // after the closing ']'.
  bool endOfListItem(int open, const std::string& item) {
    skipSpace();
    if (accept(",")) return true;
    if (accept("]")) return false;
    if (atEnd())
      throw ParseError(here(),
                       "expected ']' (to match '[' at character " + std::to_string(open + 1) + ")");
    throw ParseError(
        here(), "expected ',' or ']' after " + item + " but found '" + describeChar(peek()) + "'");
  }

  static std::string entriesText(int count) {
    return std::to_string(count) + (count == 1 ? " entry" : " entries");
  }

  // The cells of a list (parser.h): `head` holding the first item, `tail` the others, each
  // over the rest of the list; made from the last item back.
  Parsed chain(std::vector<Parsed> items, const std::vector<int>& starts, const char* head,
               const char* tail, int row) {
    Parsed rest;
    for (size_t k = items.size(); k-- > 0;) {
      auto n = detail::newNode();
      n->op = Op::Call;
      n->name = k == 0 ? head : tail;
      n->position = starts[k];
      n->index = static_cast<int>(k) + 1;
      n->symbolIndex = row;
      std::vector<Parsed> operands;
      operands.push_back(std::move(items[k]));
      if (rest.node) operands.push_back(std::move(rest));
      rest = withOperands(n, starts[k], std::move(operands));
    }
    return rest;
  }

  // The ')' closing a group or call opened at `open`.
  void expectClose(int open) {
    skipSpace();
    if (accept(")")) return;
    if (atEnd())
      throw ParseError(here(),
                       "expected ')' (to match '(' at character " + std::to_string(open + 1) + ")");
    throw ParseError(here(), "expected ')' but found '" + describeChar(peek()) + "'");
  }

  // number := digits ('.' digits?)? | '.' digits, then optionally [eE][+-]?digits
  Parsed parseNumber() {
    const size_t start = pos_;
    while (isDigit(peek()))
      ++pos_;
    if (peek() == '.') {
      ++pos_;
      while (isDigit(peek()))
        ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      size_t look = pos_ + 1;
      if (look < text_.size() && (text_[look] == '+' || text_[look] == '-')) ++look;
      if (look >= text_.size() || !isDigit(text_[look])) {
        pos_ = look;
        throw ParseError(here(), "expected digits in the exponent of a number");
      }
      pos_ = look;
      while (isDigit(peek()))
        ++pos_;
    }
    double value = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto result = std::from_chars(first, last, value);
    if (result.ec == std::errc::result_out_of_range) {
      // Too small numbers become zero; too large ones are an error.
      if (!underflows(text_.substr(start, pos_ - start)))
        throw ParseError(static_cast<int>(start), "number out of range");
      value = 0.0;
    } else if (result.ec != std::errc() || result.ptr != last)
      throw ParseError(static_cast<int>(start), "malformed number");
    auto n = detail::newNode();
    n->op = Op::Constant;
    n->value = value;
    n->position = static_cast<int>(start);
    return {n, 1};
  }

  // A dotted name, then an index, a call or nothing.
  Parsed parseNameOrCall() {
    const int start = here();
    std::string name = scanIdentifier();
    while (peek() == '.') {
      ++pos_;
      if (!isNameStart(peek())) {
        if (atEnd()) throw ParseError(here(), "expected a name after '.' but reached the end");
        throw ParseError(here(),
                         "expected a name after '.' but found '" + describeChar(peek()) + "'");
      }
      name += '.';
      name += scanIdentifier();
    }
    skipSpace();
    if (peek() == '(') return parseCall(name, start);
    auto n = detail::newNode();
    n->op = Op::Symbol;
    n->name = name;
    n->position = start;
    if (peek() == '[') {
      ++pos_;  // '['
      n->symbolIndex = parseIndex();
      if (accept(",")) n->symbolColumn = parseIndex();
      skipSpace();
      if (!accept("]")) {
        if (atEnd()) throw ParseError(here(), "expected ']' but reached the end");
        throw ParseError(here(), "expected ']' but found '" + describeChar(peek()) + "'");
      }
    }
    return {n, 1};
  }

  std::string scanIdentifier() {
    const size_t start = pos_;
    while (isNameChar(peek()))
      ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  // A positive integer index (after '[' or ',').
  int parseIndex() {
    skipSpace();
    const int at = here();
    if (!isDigit(peek())) {
      if (atEnd()) throw unexpected();
      throw ParseError(
          at, "expected a positive integer index but found '" + describeChar(peek()) + "'");
    }
    long long value = 0;
    while (isDigit(peek())) {
      value = value * 10 + (peek() - '0');
      if (value > 1000000000) throw ParseError(at, "index too large");
      ++pos_;
    }
    if (peek() == '.' || peek() == 'e' || peek() == 'E' || isNameStart(peek()))
      throw ParseError(at, "index must be a positive integer");
    if (value == 0) throw ParseError(at, "index must be a positive integer (indices start at 1)");
    skipSpace();
    return static_cast<int>(value);
  }

  // name '(' expr (',' expr)* ')'
  Parsed parseCall(const std::string& name, int start) {
    const FunctionInfo* info = nullptr;
    for (const auto& f : kFunctions)
      if (name == f.name) info = &f;
    for (const auto& f : kTimeFunctions)
      if (name == f.name) info = &f;
    for (const auto& f : kMatrixFunctions)
      if (name == f.name) info = &f;
    if (!info) throw ParseError(start, "unknown function '" + excerpt(name) + "'");
    const int open = here();
    ++pos_;  // '('
    std::vector<Parsed> args;
    skipSpace();
    if (peek() != ')') {
      args.push_back(parseExpr());
      while (accept(","))
        args.push_back(parseExpr());
    }
    expectClose(open);
    const int got = static_cast<int>(args.size());
    if (got != info->arity)
      throw ParseError(start, "function '" + std::string(info->name) + "' takes " +
                                  std::to_string(info->arity) +
                                  (info->arity == 1 ? " argument" : " arguments") + ", got " +
                                  std::to_string(got));
    if (info->op == Op::Time) return timeFunction(name, start, std::move(args));
    return makeNode(info->op, start, std::move(args), info->op == Op::Call ? name : std::string());
  }

  // step(t0) = (t >= t0), pulse(t0, T) = (t >= t0 && t < t0 + T), ramp(t0) = max(t - t0, 0):
  // written with comparisons of t, so that their switching times are events.
  Parsed timeFunction(const std::string& name, int start, std::vector<Parsed> args) {
    auto time = [&]() -> Parsed {
      auto n = detail::newNode();
      n->op = Op::Time;
      n->position = start;
      return {n, 1};
    };
    auto zero = [&]() -> Parsed {
      auto n = detail::newNode();
      n->op = Op::Constant;
      n->position = start;
      return {n, 1};
    };
    if (name == "step") return makeNode(Op::Ge, start, {time(), args[0]});
    if (name == "ramp")
      return makeNode(Op::Max, start, {makeNode(Op::Sub, start, {time(), args[0]}), zero()});
    Parsed on = makeNode(Op::Ge, start, {time(), args[0]});
    Parsed end = makeNode(Op::Add, start, {args[0], args[1]});
    Parsed off = makeNode(Op::Lt, start, {time(), std::move(end)});
    return makeNode(Op::And, start, {std::move(on), std::move(off)});
  }

  std::string_view text_;
  size_t pos_ = 0;
  int nesting_ = 0;
};

}  // namespace

namespace literal {

bool isCell(const Node& n) {
  return n.op == Op::Call &&
         (n.name == kVector || n.name == kEntries || n.name == kMatrix || n.name == kRows);
}

bool isLiteral(const Node& n) {
  return n.op == Op::Call && (n.name == kVector || n.name == kMatrix);
}

}  // namespace literal

ExprPtr parse(std::string_view text) {
  if (text.size() > 100000000) throw ParseError(0, "expression too long");
  return Parser(text).parseAll();
}

}  // namespace ergon::expr
