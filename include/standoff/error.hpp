#pragma once
// Errors that reach users, one kind per cause; error_kinds() below is the table the CLI and the
// Python module follow (docs/design.md, "Errors and exit codes", shows it):
//   InputError        bad input, naming the field, the value and what is allowed: exit 2
//   InfeasibleError   a physically impossible request (a target that outruns the aircraft, a
//                     singular matrix where an inverse is asked for): exit 2
//   NotYetError       a planned capability that is not built yet: exit 3
//   IoError           a file or the system failed (cannot write, disk full, SQLite): exit 4
//   NotConvergedError an optimisation stopped without converging (`standoff optimize`): exit 4,
//                     with the optimiser's reason; never a silent half-result
//   UnavailableError  a capability this build or installation lacks (MPI, the Python package,
//                     a source tree): exit 5
//   InternalError     a broken invariant, a defect of standoff, never of the input: exit 1
// Invariants cheap enough to check always throw InternalError; the others are debug assertions.
// The CLI prints any of them as one line on stderr; Python exceptions: see error_kinds().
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

// A capability this build or installation lacks although standoff has it (e.g. MPI when built
// without it); the message says how to get it.
class UnavailableError : public Error {
 public:
  using Error::Error;
};

// Reading or writing a file, or a system call, failed; the message names the file.
class IoError : public Error {
 public:
  using Error::Error;
};

// An optimisation stopped at a limit or failed (NLopt's reason in the message): its result is
// not the optimum, so there is none to return.
class NotConvergedError : public Error {
 public:
  using Error::Error;
};
// An invariant of standoff's own code does not hold: a defect to report, never bad input.
class InternalError : public Error {
 public:
  using Error::Error;
};

// The kinds above as one table: what the CLI prints before the message, its exit status and
// the Python exception (docs/design.md shows the same table; tests/error checks both).
enum class ErrorKind { input, infeasible, not_yet, io, not_converged, unavailable, internal };

struct ErrorKindInfo {
  ErrorKind kind;
  std::string_view type_name;         // "InputError", ...
  int exit_status;                    // of the CLI
  std::string_view message_prefix;    // printed before the message: "", "not yet: ", ...
  std::string_view python_exception;  // "ValueError", ...
};

// Every kind, in the order of the table above.
std::span<const ErrorKindInfo> error_kinds();

// The kind of an exception: a standoff error by its type (the base Error counts as bad input);
// anything else (std::logic_error, std::bad_alloc, ...) is a defect, ErrorKind::internal.
ErrorKind error_kind(const std::exception& error);

const ErrorKindInfo& describe(ErrorKind kind);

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
