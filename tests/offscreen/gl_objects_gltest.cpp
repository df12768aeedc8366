// GL names are deleted with their owners: a moved-from owner gives its name
// up, and a renderer built, used and destroyed (again and again, or failing
// part-way) leaves no GL object behind in its context.

#include "gl_objects.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "frame_renderer.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

/// Names 1..kScan that are live GL objects of any kind the renderer makes,
/// listed as "buffer 3" etc. (GL hands out small names first.)
std::vector<std::string> liveObjects() {
  constexpr GLuint kScan = 512;
  std::vector<std::string> live;
  for (GLuint name = 1; name <= kScan; ++name) {
    if (glIsBuffer(name)) live.push_back("buffer " + std::to_string(name));
    if (glIsVertexArray(name)) live.push_back("vertex array " + std::to_string(name));
    if (glIsFramebuffer(name)) live.push_back("framebuffer " + std::to_string(name));
    if (glIsRenderbuffer(name)) live.push_back("renderbuffer " + std::to_string(name));
    if (glIsTexture(name)) live.push_back("texture " + std::to_string(name));
    if (glIsShader(name)) live.push_back("shader " + std::to_string(name));
    if (glIsProgram(name)) live.push_back("program " + std::to_string(name));
  }
  return live;
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += n + "\n";
  return out;
}

class GlObjectsOnBackend : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    ContextRequest request;
    request.backend = GetParam();
    context_ = createContext(request);
    context_->makeCurrent();
    ASSERT_TRUE(liveObjects().empty()) << list(liveObjects());
  }
  std::unique_ptr<GlContext> context_;
};

TEST_P(GlObjectsOnBackend, OwnerDeletesItsNameAndAMoveHandsItOver) {
  GlBuffer buffer = GlBuffer::create();
  const GLuint name = buffer.id();
  ASSERT_NE(name, 0u);
  glBindBuffer(GL_ARRAY_BUFFER, name);  // a generated name is an object once bound
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  ASSERT_TRUE(glIsBuffer(name));
  GlBuffer moved(std::move(buffer));
  EXPECT_EQ(moved.id(), name);
  buffer.reset();  // the moved-from owner is empty: deletes nothing
  EXPECT_TRUE(glIsBuffer(name));
  moved = GlBuffer();
  EXPECT_FALSE(glIsBuffer(name));

  {
    const GlProgram program = GlProgram::create();
    const GlShader shader = GlShader::create(GL_VERTEX_SHADER);
    EXPECT_TRUE(glIsProgram(program.id()));
    EXPECT_TRUE(glIsShader(shader.id()));
  }
  EXPECT_TRUE(liveObjects().empty()) << list(liveObjects());
}

TEST_P(GlObjectsOnBackend, RendererLeavesNoObjectBehind) {
  const Scene scene = test::tinyScene();
  const RenderSettings settings = parseRenderSettings(scene);
  for (int samples : {4, 1, 4}) {
    {
      FrameRenderer renderer(*context_, settings.width, settings.height, samples);
      const SceneModels models = loadSceneModels(renderer, settings.assets);
      FramePixels pixels;
      renderer.render(buildFrame(scene, settings, models, nullptr, cameraTrack(settings, nullptr)[0]), true,
                      pixels);
      // The check can see the renderer's objects while they exist.
      EXPECT_FALSE(liveObjects().empty());
    }
    EXPECT_TRUE(liveObjects().empty()) << samples << " samples:\n" << list(liveObjects());
  }
  // Failing before any object exists (a sample count the context does not have).
  EXPECT_THROW(FrameRenderer(*context_, settings.width, settings.height, 64), InputError);
  EXPECT_TRUE(liveObjects().empty()) << list(liveObjects());
}

/// Leaves GL_INVALID_ENUM pending: the renderer's next glGetError check
/// fails, after the work before it was done.
void raiseGlError() { glBindBuffer(GL_NONE, 0); }

TEST_P(GlObjectsOnBackend, FailingPartWayLeavesNoObjectBehind) {
  const Scene scene = test::tinyScene();
  const RenderSettings settings = parseRenderSettings(scene);
  // The constructor checks for errors once, after making its programs,
  // framebuffers and attachments.
  raiseGlError();
  EXPECT_THROW(FrameRenderer(*context_, settings.width, settings.height, 4), std::runtime_error);
  EXPECT_TRUE(liveObjects().empty()) << list(liveObjects());
  // An upload checks after creating every part's buffers and vertex array.
  FrameRenderer renderer(*context_, settings.width, settings.height, 4);
  const std::vector<std::string> before = liveObjects();
  const Model pole = loadModel(settings.assets.pole);
  raiseGlError();
  EXPECT_THROW(renderer.addModel(pole), std::runtime_error);
  EXPECT_EQ(liveObjects(), before) << list(liveObjects());
  EXPECT_EQ(renderer.addModel(pole), 0);  // the failed upload took no index
}

INSTANTIATE_TEST_SUITE_P(Offscreen, GlObjectsOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
