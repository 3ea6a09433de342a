// The headless context: made without a display, and a clear error when it
// cannot be.

#include "mote/render/context.hpp"

#include <cstdlib>

#include <gtest/gtest.h>

#include "render_support.hpp"

namespace mote::render {
namespace {

TEST(HeadlessContext, RendersWithoutADisplay) {
    const std::string& d = test::renderer().context().description();
    EXPECT_NE(d.find("OpenGL"), std::string::npos) << d;
    std::cout << "[ context  ] " << d << "\n";
}

TEST(HeadlessContext, FailureSaysWhatWasTried) {
    ::setenv("MOTE_EGL_METHOD", "no-such-method", 1);
    std::vector<ContextAttempt> attempts;
    const std::unique_ptr<HeadlessContext> context = HeadlessContext::create(&attempts);
    ::unsetenv("MOTE_EGL_METHOD");
    test::renderer().context();  // the shared context is still usable afterwards
    EXPECT_EQ(context, nullptr);
    const std::string message = HeadlessContext::describe_failure(attempts);
    EXPECT_NE(message.find("no-such-method"), std::string::npos) << message;
    EXPECT_NE(message.find("Tried"), std::string::npos) << message;
}

TEST(HeadlessContext, EveryMethodIsReportedWhenOneIsForced) {
    ::setenv("MOTE_EGL_METHOD", "surfaceless", 1);
    std::vector<ContextAttempt> attempts;
    std::unique_ptr<HeadlessContext> context = HeadlessContext::create(&attempts);
    ::unsetenv("MOTE_EGL_METHOD");
    ASSERT_EQ(attempts.size(), 1u);
    EXPECT_NE(attempts[0].method.find("surfaceless"), std::string::npos);
    // Either it worked (llvmpipe) or it says why; never silent.
    EXPECT_TRUE(context != nullptr || !attempts[0].failure.empty());
}

}  // namespace
}  // namespace mote::render
