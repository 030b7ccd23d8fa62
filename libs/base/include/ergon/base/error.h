#pragma once
// The project's exception family: every error that reaches a user is one of these.

#include <cstddef>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace ergon {

/// Base of all Ergon errors; what() is the one-line message shown to the user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A defect in Ergon itself (a broken invariant), never the user's fault.
class InternalError : public Error {
 public:
  using Error::Error;
};

/// Bad input: a model file, an expression, a command-line value. The message names the
/// file, the component path, the element and the position where they are known.
class InputError : public Error {
 public:
  using Error::Error;
};

/// The numerical solution failed (singular system, convergence, NaN).
class SolverError : public Error {
 public:
  using Error::Error;
};

}  // namespace ergon

// (The comparisons of captured values are the caller's; signedness is the caller's business too.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wsign-compare"

namespace ergon::detail {

// ERGON_ASSERT's decomposition of its condition: `Decomposer() <= a < b` captures a and b (the
// relational and equality operators bind looser than <=), so that a failure can print the
// values involved. Conditions joined by && or || use the built-in operators (which
// short-circuit) and are checked as a whole, without values.

/// Text of a value for an assertion message: streamed when it can be, its number for an
/// enumeration, "?" otherwise.
template <class T, class = void>
struct Streamable : std::false_type {};
template <class T>
struct Streamable<T,
                  std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};
template <class T>
std::string assertValueText(const T& value) {
  if constexpr (std::is_same_v<T, std::nullptr_t>) {
    return "nullptr";
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    return std::to_string(static_cast<long long>(value));
  } else if constexpr (Streamable<T>::value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
  } else {
    return "?";
  }
}

/// `lhs op rhs`, holding references to both sides (alive until the end of the assertion's
/// one full-expression).
template <class L, class R>
struct AssertBinary {
  const L& lhs;
  const R& rhs;
  const char* op;
  bool holds;
  bool ok() const { return holds; }
  std::string values() const {
    return assertValueText(lhs) + " " + op + " " + assertValueText(rhs);
  }
  /// For && and || (the built-in ones: they short-circuit; the whole condition shows no values).
  explicit operator bool() const { return ok(); }
};

/// The left side of a condition, and the comparisons that capture the right one.
template <class L>
struct AssertLhs {
  const L& lhs;
  bool ok() const { return static_cast<bool>(lhs); }
  std::string values() const { return assertValueText(lhs); }
  template <class R>
  AssertBinary<L, R> operator==(const R& r) const {
    return {lhs, r, "==", lhs == r};
  }
  template <class R>
  AssertBinary<L, R> operator!=(const R& r) const {
    return {lhs, r, "!=", lhs != r};
  }
  template <class R>
  AssertBinary<L, R> operator<(const R& r) const {
    return {lhs, r, "<", lhs < r};
  }
  template <class R>
  AssertBinary<L, R> operator<=(const R& r) const {
    return {lhs, r, "<=", lhs <= r};
  }
  template <class R>
  AssertBinary<L, R> operator>(const R& r) const {
    return {lhs, r, ">", lhs > r};
  }
  template <class R>
  AssertBinary<L, R> operator>=(const R& r) const {
    return {lhs, r, ">=", lhs >= r};
  }
  /// For && and || (the built-in ones: they short-circuit; the whole condition shows no values).
  explicit operator bool() const { return ok(); }
};

struct AssertDecomposer {
  template <class L>
  AssertLhs<L> operator<=(const L& lhs) const {
    return {lhs};
  }
};

/// Throws the InternalError of a failed ERGON_ASSERT.
[[noreturn]] inline void assertFailed(const char* condition, const std::string& values,
                                      const char* file, int line) {
  std::string message = std::string("internal error: ") + condition;
  if (!values.empty()) message += " (" + values + ")";
  throw ::ergon::InternalError(message + " at " + file + ":" + std::to_string(line));
}

/// ERGON_ASSERT's check, in the same full-expression as the condition (so the references to
/// its operands are alive).
template <class Check>
inline void assertHolds(const Check& check, const char* condition, const char* file, int line) {
  if (!check.ok()) assertFailed(condition, check.values(), file, line);
}
/// A condition joined by && or ||: no values to show.
inline void assertHolds(bool holds, const char* condition, const char* file, int line) {
  if (!holds) assertFailed(condition, std::string(), file, line);
}

}  // namespace ergon::detail

#pragma GCC diagnostic pop

/// Throws ergon::InternalError naming the failed condition, the values of its two sides when
/// it is one comparison (`i < n` fails as "internal error: i < n (7 < 3) at file:line"), and
/// its place in the source.
#define ERGON_ASSERT(cond)                                                               \
  do {                                                                                   \
    _Pragma("GCC diagnostic push")                                                       \
        _Pragma("GCC diagnostic ignored \"-Wparentheses\"")::ergon::detail::assertHolds( \
            ::ergon::detail::AssertDecomposer() <= cond, #cond, __FILE__, __LINE__);     \
    _Pragma("GCC diagnostic pop")                                                        \
  } while (0)
