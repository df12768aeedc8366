// GL names as move-only owners (offscreen/src/gl_objects.h): the types' rules,
// checked at compile time, and what an empty owner does without a context.
// (Creating and deleting real names: gl_objects_gltest.cpp.)

#include "gl_objects.h"

#include <gtest/gtest.h>

#include <type_traits>
#include <utility>

namespace liondance {
namespace {

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T> &&
                           std::is_nothrow_destructible_v<T>;

static_assert(kMoveOnly<GlBuffer>);
static_assert(kMoveOnly<GlVertexArray>);
static_assert(kMoveOnly<GlFramebuffer>);
static_assert(kMoveOnly<GlRenderbuffer>);
static_assert(kMoveOnly<GlTexture>);
static_assert(kMoveOnly<GlShader>);
static_assert(kMoveOnly<GlProgram>);
// A name cannot be adopted from a bare GLuint by accident, and the kinds do
// not convert into each other.
static_assert(!std::is_constructible_v<GlBuffer, GLuint>);
static_assert(!std::is_constructible_v<GlBuffer, GlVertexArray&&>);
static_assert(!std::is_assignable_v<GlProgram&, GlShader&&>);

TEST(GlObjectsValidity, EmptyOwnersNeedNoContext) {
  // No context exists in this process: GL entry points are null, so any GL
  // call here would crash. Empty owners make none.
  GlBuffer a;
  EXPECT_EQ(a.id(), 0u);
  GlBuffer b(std::move(a));
  a = std::move(b);
  a.reset();
  EXPECT_EQ(a.id(), 0u);
  EXPECT_EQ(b.id(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty by contract
}

}  // namespace
}  // namespace liondance
