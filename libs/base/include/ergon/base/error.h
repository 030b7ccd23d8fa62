#pragma once
// The project's exception family: every error that reaches a user is one of these.

#include <stdexcept>
#include <string>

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

/// Throws ergon::InternalError naming the failed condition and its place in the source.
#define ERGON_ASSERT(cond)                                                              \
  do {                                                                                  \
    if (!(cond))                                                                        \
      throw ::ergon::InternalError(std::string("internal error: ") + #cond + " at " +   \
                                   __FILE__ + ":" + std::to_string(__LINE__));          \
  } while (0)
