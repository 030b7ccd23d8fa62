#pragma once
// Parsing expression text.

#include <cstddef>
#include <string>
#include <string_view>

#include "ergon/base/error.h"
#include "ergon/expr/node.h"

namespace ergon::expr {

/// A syntax error at a 0-based character offset of the parsed text.
class ParseError : public InputError {
 public:
  ParseError(int position, const std::string& message)
      : InputError("at character " + std::to_string(position + 1) + ": " + message),
        position_(position),
        message_(message) {}
  int position() const { return position_; }  ///< 0-based offset
  const std::string& detail() const { return message_; }

 private:
  int position_;
  std::string message_;
};

/// Deepest nesting of parentheses, function calls, prefix operators and exponents that
/// parse() accepts.
constexpr int kMaxExpressionNesting = 200;
/// Deepest tree that parse() makes (long operator chains nest without parentheses): every
/// parsed tree has at most this many nodes on a path from its root to a leaf.
constexpr int kMaxExpressionDepth = 2000;

/// The most characters of an expression that an error message quotes (see excerpt()).
constexpr size_t kMaxQuotedLength = 200;

/// `text` as an error message quotes it: the whole text when it has at most
/// kMaxQuotedLength characters, otherwise that many around the 0-based `position` (from the
/// start when `position` is negative), with "..." where it was cut; control characters are
/// written as \xNN. The messages of the expression code and of the flattening that quote an
/// expression or a name from the input go through this, so that none grows with its input. A
/// cut never splits a UTF-8 sequence.
std::string excerpt(std::string_view text, int position = -1);

/// Parses text such as "k*q^3 + if(t > 1, 2, -sin(pi*t))".
/// Grammar (lowest precedence first):
///   expr   := or
///   or     := and ('||' and)*          and := cmp ('&&' cmp)*
///   cmp    := sum (('<'|'<='|'>'|'>='|'=='|'!=') sum)?
///   sum    := prod (('+'|'-') prod)*   prod := unary (('*'|'/') unary)*
///   unary  := ('-'|'+'|'!') unary | power
///   power  := atom ('^' unary)?        (right-associative; -2^2 = -4, 2^-1 = 0.5)
///   atom   := number | name ('[' integer (',' integer)? ']')? | name '(' args ')' | '(' expr ')'
///             | literal
///   literal:= '[' expr (',' expr)* ']'            (a column vector, [a, b, c])
///           | '[' row (',' row)* ']'              (a matrix by rows, [[a, b], [c, d]])
///   row    := '[' expr (',' expr)* ']'            (every row as long as the first)
///   name   := [A-Za-z_][A-Za-z0-9_]* ('.' [A-Za-z_][A-Za-z0-9_]*)*
/// Functions: sin cos tan asin acos atan exp log sqrt abs sign (one argument),
/// atan2 min max (two), if (three), and the functions of time step(t0) = (t >= t0),
/// pulse(t0, T) = (t >= t0 && t < t0 + T) and ramp(t0) = max(t - t0, 0), returned in those
/// forms (with a Time leaf for t), and the matrix functions transpose(M), skew(v), cross(a, b),
/// dot(a, b), norm(v) and identity(n) as Op::Call nodes named after the function, and vector and
/// matrix literals as chains of Op::Call nodes (see the literal names below); expandMatrix
/// (matrix_expression.h), which every caller of parse() uses, turns both into scalar trees. Names
/// are returned as Symbol nodes, including pi, e and t: resolving them is the caller's job (see
/// resolve.h). Throws ParseError with the position of the offending character, also for text nested
/// deeper than kMaxExpressionNesting or making a tree deeper than kMaxExpressionDepth.
ExprPtr parse(std::string_view text);

/// The names of the Op::Call nodes a literal is parsed into: a chain of cells, each holding
/// one entry (or row) and, unless it is the last, the cell of the rest of its list:
///   [a, b, c]        -> "[]"(a, ","(b, ","(c)))
///   [[a, b], [c, d]] -> "[[]]"("[]"(a, ","(b)), ";"("[]"(c, ","(d))))
/// A cell's `position` is where its entry (or row) starts, its `index` the entry's (or row's)
/// 1-based number in its list, and an entry cell's `symbolIndex` its row (0 in a vector).
/// Nothing else makes Call nodes of these names: a function cannot be called "[]".
namespace literal {
constexpr const char* kVector = "[]";    ///< a vector literal or a matrix's row: entry 1, rest
constexpr const char* kEntries = ",";    ///< the entries after the first
constexpr const char* kMatrix = "[[]]";  ///< a matrix literal: row 1 (a kVector), rest
constexpr const char* kRows = ";";       ///< the rows after the first
/// True for a cell of a literal (any of the four names).
bool isCell(const Node& n);
/// True for the first cell of a literal (kVector or kMatrix): the literal as a whole.
bool isLiteral(const Node& n);
}  // namespace literal

}  // namespace ergon::expr
