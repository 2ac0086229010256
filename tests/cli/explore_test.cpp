// `standoff explore`: its help teaches, a bad port is a usage error. Serving the page itself is
// checked by the browser test (scripts/test-web.sh), which needs emscripten and chromium.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

TEST(ExploreCli, HelpSaysWhereItServesAndHowItBuilds) {
  const auto result = run_cli("explore --help");
  EXPECT_EQ(result.status, 0);
  EXPECT_THAT(result.output, HasSubstr("127.0.0.1"));
  EXPECT_THAT(result.output, HasSubstr("emscripten"));
  EXPECT_THAT(result.output, HasSubstr("standoff explore --port 8080"));
  EXPECT_THAT(run_cli("--help").output, HasSubstr("explore"));
}

TEST(ExploreCli, PortOutOfRangeIsAUsageError) {
  const auto result = run_cli("explore --port 70000");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("--port"));
}

}  // namespace
}  // namespace standoff::testing
