// Wire names of the error codes.

#include "ergon/ipc/error_code.h"

#include <array>
#include <utility>

namespace ergon::ipc {

namespace {

// Every code with its wire name, in declaration order.
constexpr std::array<std::pair<ErrorCode, std::string_view>, 12> kNames = {{
    {ErrorCode::Syntax, "syntax"},
    {ErrorCode::Keyword, "keyword"},
    {ErrorCode::Count, "count"},
    {ErrorCode::Number, "number"},
    {ErrorCode::NonFinite, "non-finite"},
    {ErrorCode::Sequence, "sequence"},
    {ErrorCode::Unexpected, "unexpected"},
    {ErrorCode::TooLong, "too-long"},
    {ErrorCode::Version, "version"},
    {ErrorCode::Name, "name"},
    {ErrorCode::Unsupported, "unsupported"},
    {ErrorCode::Internal, "internal"},
}};

}  // namespace

std::string_view toString(ErrorCode code) {
  // Look the code up in the table.
  for (const auto& [c, name] : kNames)
    if (c == code) return name;
  return "internal";
}

std::optional<ErrorCode> errorCodeFromString(std::string_view name) {
  // Look the name up in the table.
  for (const auto& [c, n] : kNames)
    if (n == name) return c;
  return std::nullopt;
}

}  // namespace ergon::ipc
