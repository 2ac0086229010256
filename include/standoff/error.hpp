#pragma once
// Errors that reach users. Bad user input throws InputError whose message names the field, the
// value and what is allowed; a request that is physically impossible (a target that outruns the
// aircraft, a singular information matrix where an inverse is asked for) throws InfeasibleError.
// Internal invariants are debug assertions, not exceptions. The CLI turns any standoff::Error into
// one line on stderr and exit status 2; the Python module raises ValueError with the same text.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace standoff {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  using Error::Error;
  // "<field> = <value>: <allowed>", e.g. "sensor.range_sigma_m = -1: must be > 0 (or inf)".
  InputError(std::string_view field, std::string_view value, std::string_view allowed);
};

class InfeasibleError : public Error {
 public:
  using Error::Error;
};

// A capability that is planned but not built yet; says so instead of pretending.
class NotYetError : public Error {
 public:
  using Error::Error;
};

// Formats a double for messages: shortest round-trip form, "inf", "-inf", "nan".
std::string format_value(double value);

// The candidate nearest to `word` by edit distance (case-insensitive), or "" when none is close
// enough to be a plausible typo (distance <= max(2, length / 3), or one is a prefix of the other).
// For the "did you mean" part of messages.
std::string closest_name(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace standoff
