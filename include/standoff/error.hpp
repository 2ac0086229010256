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

// Plausible magnitudes (docs/scenario-files.md, "Plausible values"): lengths, speeds, times and
// radii are at most 1e9 in the unit of their key, and those that must be > 0 at least 1e-9. Far
// beyond any physical scenario, the bounds keep every intermediate of the guidance and the
// information (squared ranges and speeds, 1/σ²) within the range of a double.
inline constexpr double max_plausible_magnitude = 1e9;
inline constexpr double min_plausible_positive = 1e-9;

// Throws InputError(field, value, ...) unless min_plausible_positive <= value <=
// max_plausible_magnitude: "must be finite and > 0 (what)" for a value that is not, else "must
// be in [1e-9, 1e9] (what)".
void require_plausible_positive(double value, std::string_view field, std::string_view what);

// The candidate nearest to `word` by edit distance (case-insensitive), or "" when none is close
// enough to be a plausible typo (distance <= max(2, length / 3), or one is a prefix of the other).
// For the "did you mean" part of messages.
std::string closest_name(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace standoff
