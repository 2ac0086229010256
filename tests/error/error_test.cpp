// The error kinds as one table (error.hpp): every kind's exit status, message prefix and Python
// exception, the kind of every exception type, and docs/design.md's copy of the table.
#include "standoff/error.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace standoff {
namespace {

using ::testing::HasSubstr;

TEST(ErrorKinds, EachTypeHasItsKindExitStatusAndPythonException) {
  struct Expected {
    ErrorKind kind;
    int exit_status;
    const char* prefix;
    const char* python;
  };
  const auto check = [](const std::exception& error, Expected expected) {
    SCOPED_TRACE(error.what());
    EXPECT_EQ(error_kind(error), expected.kind);
    const ErrorKindInfo& info = describe(error_kind(error));
    EXPECT_EQ(info.exit_status, expected.exit_status);
    EXPECT_EQ(info.message_prefix, expected.prefix);
    EXPECT_EQ(info.python_exception, expected.python);
  };
  check(InputError("f", "1", "must be > 2"), {ErrorKind::input, 2, "", "ValueError"});
  check(InfeasibleError("outruns"), {ErrorKind::infeasible, 2, "", "ValueError"});
  check(NotYetError("planned"), {ErrorKind::not_yet, 3, "not yet: ", "NotImplementedError"});
  check(IoError("cannot write"), {ErrorKind::io, 4, "", "OSError"});
  check(NotConvergedError("MAXEVAL_REACHED"),
        {ErrorKind::not_converged, 4, "did not converge: ", "RuntimeError"});
  check(UnavailableError("no MPI"), {ErrorKind::unavailable, 5, "not available: ", "RuntimeError"});
  check(InternalError("broken"), {ErrorKind::internal, 1, "internal error: ", "RuntimeError"});
  // the base class counts as bad input; anything that is not a standoff error is a defect
  check(Error("plain"), {ErrorKind::input, 2, "", "ValueError"});
  check(std::logic_error("misuse"), {ErrorKind::internal, 1, "internal error: ", "RuntimeError"});
  check(std::bad_alloc(), {ErrorKind::internal, 1, "internal error: ", "RuntimeError"});
}

TEST(ErrorKinds, TheTableHasOneRowPerKindAndDistinctExitStatusesPerCause) {
  std::set<ErrorKind> kinds;
  std::set<int> statuses;
  for (const ErrorKindInfo& info : error_kinds()) {
    EXPECT_TRUE(kinds.insert(info.kind).second) << info.type_name;
    EXPECT_EQ(&describe(info.kind), &info) << info.type_name;
    statuses.insert(info.exit_status);
  }
  EXPECT_EQ(kinds.size(), 7u);
  EXPECT_EQ(statuses, (std::set<int>{1, 2, 3, 4, 5}));  // input and infeasible share 2, io and not_converged 4
}

TEST(ErrorKinds, DesignDocListsTheSameTable) {
  // docs/design.md, "Errors and exit codes": one row per kind, `Type` | ... | exit | `Python`.
  std::ifstream file(std::string(STANDOFF_SOURCE_DIR) + "/docs/design.md");
  ASSERT_TRUE(file) << "cannot read docs/design.md";
  std::stringstream contents;
  contents << file.rdbuf();
  const std::string page = contents.str();
  for (const ErrorKindInfo& info : error_kinds()) {
    const std::string start = fmt::format("| `{}` |", info.type_name);
    const auto row = page.find(start);
    ASSERT_NE(row, std::string::npos) << info.type_name;
    const std::string line = page.substr(row, page.find('\n', row) - row);
    EXPECT_THAT(line, HasSubstr(fmt::format("| {} |", info.exit_status))) << line;
    EXPECT_THAT(line, HasSubstr(fmt::format("| `{}` |", info.python_exception))) << line;
  }
}

}  // namespace
}  // namespace standoff
