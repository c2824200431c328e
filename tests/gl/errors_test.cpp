// What a GL entry point reports when an exception reaches it (dispatch.cpp): running
// out of memory is GL_OUT_OF_MEMORY; anything else is softlight's bug, reported on
// stderr as "softlight-gl: internal error in <entry point>: <what>", and the process
// stops when the build has no NDEBUG or SOFTLIGHT_ABORT_ON_INTERNAL_ERROR=1 (which
// CTest sets for every test).
#include <cstdlib>
#include <string>

#include "gl/allocation_fault.hpp"
#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

// glTexImage2D of 2048 x 2048 texels without pixels: its one large allocation is the
// level's texels (16 bytes each, 64 MiB), nothing else it does asks for 8 MiB.
constexpr std::size_t kTexelBytes = std::size_t{8} << 20;
void specify_large_texture() {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
}

GLint level0_width() {
  GLint w = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  return w;
}

// Sets or clears an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      old_ = old;
      had_ = true;
    }
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(GlErrors, AllocationFailureIsOutOfMemory) {
  GlContext gl{8, 8};
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  fail_next_allocation(kTexelBytes, AllocationFault::kBadAlloc);
  specify_large_texture();
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_EQ(level0_width(), 0) << "the failed call changed the texture";
  // Memory is there again: the same call now succeeds.
  specify_large_texture();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level0_width(), 2048);
}

void internal_error_under_the_variable() {
  ScopedEnv env("SOFTLIGHT_ABORT_ON_INTERNAL_ERROR", "1");
  GlContext gl{8, 8};
  fail_next_allocation(kTexelBytes, AllocationFault::kOutOfRange);
  specify_large_texture();
}

TEST(GlErrorsDeathTest, InternalErrorAbortsUnderTheVariable) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(internal_error_under_the_variable(),
               "softlight-gl: internal error in glTexImage2D: test fault");
}

#ifdef NDEBUG
// A release build used by a program keeps running: the message is the report, and the
// GL error says nothing it does not mean.
TEST(GlErrors, InternalErrorWithoutTheVariableIsReportedAndNotOutOfMemory) {
  ScopedEnv env("SOFTLIGHT_ABORT_ON_INTERNAL_ERROR", nullptr);
  GlContext gl{8, 8};
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  fail_next_allocation(kTexelBytes, AllocationFault::kOutOfRange);
  ::testing::internal::CaptureStderr();
  specify_large_texture();
  const std::string message = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(message, "softlight-gl: internal error in glTexImage2D: test fault\n");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level0_width(), 0);
  // The context is still usable.
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(gl.rgba(0, 0), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
#endif

}  // namespace
}  // namespace softlight::test
