#include "standoff/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

namespace standoff {
namespace {

std::string lower(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(std::string_view word, std::span<const std::string_view> candidates) {
  const std::string needle = lower(word);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto candidate : candidates) {
    const std::string name = lower(candidate);
    const std::size_t distance = edit_distance(needle, name);
    const std::size_t length = std::max(needle.size(), name.size());
    const bool prefix =
        needle.size() >= 3 && (name.starts_with(needle) || needle.starts_with(name));
    const bool close = distance <= std::max<std::size_t>(2, length / 3) || prefix;
    if (close && distance < best_distance && distance < length) {
      best = std::string(candidate);
      best_distance = distance;
    }
  }
  return best;
}

InputError::InputError(std::string_view field, std::string_view value, std::string_view allowed)
    : Error(fmt::format("{} = {}: {}", field, value, allowed)) {}

void require_plausible_positive(double value, std::string_view field, std::string_view what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(field, format_value(value), fmt::format("must be finite and > 0 ({})", what));
  }
  if (!(value >= min_plausible_positive && value <= max_plausible_magnitude)) {
    throw InputError(field, format_value(value), fmt::format("must be in [1e-9, 1e9] ({})", what));
  }
}

std::span<const ErrorKindInfo> error_kinds() {
  static constexpr ErrorKindInfo kinds[] = {
      {ErrorKind::input, "InputError", 2, "", "ValueError"},
      {ErrorKind::infeasible, "InfeasibleError", 2, "", "ValueError"},
      {ErrorKind::not_yet, "NotYetError", 3, "not yet: ", "NotImplementedError"},
      {ErrorKind::io, "IoError", 4, "", "OSError"},
      {ErrorKind::not_converged, "NotConvergedError", 4, "did not converge: ", "RuntimeError"},
      {ErrorKind::unavailable, "UnavailableError", 5, "not available: ", "RuntimeError"},
      {ErrorKind::internal, "InternalError", 1, "internal error: ", "RuntimeError"},
  };
  return kinds;
}

ErrorKind error_kind(const std::exception& error) {
  if (dynamic_cast<const InfeasibleError*>(&error)) return ErrorKind::infeasible;
  if (dynamic_cast<const NotYetError*>(&error)) return ErrorKind::not_yet;
  if (dynamic_cast<const IoError*>(&error)) return ErrorKind::io;
  if (dynamic_cast<const NotConvergedError*>(&error)) return ErrorKind::not_converged;
  if (dynamic_cast<const UnavailableError*>(&error)) return ErrorKind::unavailable;
  if (dynamic_cast<const InternalError*>(&error)) return ErrorKind::internal;
  if (dynamic_cast<const Error*>(&error)) return ErrorKind::input;  // InputError, or the base
  return ErrorKind::internal;
}

const ErrorKindInfo& describe(ErrorKind kind) {
  for (const ErrorKindInfo& info : error_kinds()) {
    if (info.kind == kind) return info;
  }
  throw InternalError("describe: an ErrorKind without a row in error_kinds()");
}

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

}  // namespace standoff
