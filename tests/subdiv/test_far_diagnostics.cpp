// Tests that OpenSubdiv's process-global error and warning callbacks are captured only for a call's duration and become exceptions.
#include "../../libremesh/src/subdiv/far_topology.h"

#include "remesh/core/errors.h"

#include <gtest/gtest.h>

#include <string>

namespace remesh::subdiv_detail {
namespace {

TEST(FarDiagnostics, ErrorsBecomeExceptionsAndWarningsAreKept)
{
    FarDiagnostics capture;
    EXPECT_NO_THROW(capture.throw_if_error("to test"));
    Far::Warning("careful %d", 7);
    ASSERT_EQ(capture.warnings().size(), 1u);
    EXPECT_EQ(capture.warnings()[0], "careful 7");
    Far::Error(Far::FAR_RUNTIME_ERROR, "broken %s", "topology");
    try {
        capture.throw_if_error("to test");
        ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("broken topology"), std::string::npos) << e.what();
    }
}

TEST(FarDiagnostics, NestedCapturesEachSeeOnlyTheirOwnMessages)
{
    FarDiagnostics outer;
    {
        FarDiagnostics inner;
        Far::Warning("inner");
        EXPECT_EQ(inner.warnings().size(), 1u);
    }
    EXPECT_TRUE(outer.warnings().empty());
    Far::Warning("outer");
    EXPECT_EQ(outer.warnings().size(), 1u);
}

} // namespace
} // namespace remesh::subdiv_detail
