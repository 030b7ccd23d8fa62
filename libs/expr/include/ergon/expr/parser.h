#pragma once
// Parsing expression text.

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
        position_(position), message_(message) {}
  int position() const { return position_; }     ///< 0-based offset
  const std::string& detail() const { return message_; }
 private:
  int position_;
  std::string message_;
};

/// Parses text such as "k*q^3 + if(t > 1, 2, -sin(pi*t))".
/// Grammar (lowest precedence first):
///   expr   := or
///   or     := and ('||' and)*          and := cmp ('&&' cmp)*
///   cmp    := sum (('<'|'<='|'>'|'>='|'=='|'!=') sum)?
///   sum    := prod (('+'|'-') prod)*   prod := unary (('*'|'/') unary)*
///   unary  := ('-'|'+'|'!') unary | power
///   power  := atom ('^' unary)?        (right-associative; -2^2 = -4, 2^-1 = 0.5)
///   atom   := number | name ('[' integer ']')? | name '(' args ')' | '(' expr ')'
///   name   := [A-Za-z_][A-Za-z0-9_]* ('.' [A-Za-z_][A-Za-z0-9_]*)*
/// Functions: sin cos tan asin acos atan exp log sqrt abs sign (one argument),
/// atan2 min max (two), if (three). Names are returned as Symbol nodes, including
/// pi, e and t: resolving them is the caller's job (see resolve.h).
/// Throws ParseError with the position of the offending character.
ExprPtr parse(std::string_view text);

}  // namespace ergon::expr
