// Every shader program the renderer links (offscreen/shaders, embedded by
// the build) compiles and links in every variant, so a typo in a .glsl file
// fails here, naming the program, and not in a render.

#include "shaders.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "test_support.h"

namespace liondance {
namespace {

class ShadersOnBackend : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    ContextRequest request;
    request.backend = GetParam();
    context_ = createContext(request);
    context_->makeCurrent();
  }
  std::unique_ptr<GlContext> context_;
};

TEST(Shaders, EmbeddedStagesAreWholeWithTheirIncludesResolved) {
  for (const char* stage : {shader_source::kColorVert, shader_source::kColorFrag, shader_source::kDepthFrag,
                            shader_source::kSkyVert, shader_source::kSkyFrag}) {
    const std::string text = stage;
    EXPECT_NE(text.find("void main()"), std::string::npos) << text;
    EXPECT_EQ(text.find("#include"), std::string::npos) << text;
    EXPECT_EQ(text.find("#version"), std::string::npos) << "the version is put in front at run time\n"
                                                        << text;
  }
  // output.glsl, included by both fragment shaders that write colour.
  EXPECT_NE(std::string(shader_source::kColorFrag).find("vec3 toOutput("), std::string::npos);
  EXPECT_NE(std::string(shader_source::kSkyFrag).find("vec3 toOutput("), std::string::npos);
}

TEST(Shaders, ProgramsListEveryVariant) {
  const std::vector<ProgramSource> all = programSources(4);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(kColorVariants) + 2);
  EXPECT_EQ(all[0].name, "color");
  EXPECT_EQ(all[3].name, "color shadowed textured");
  EXPECT_NE(all[3].vertex.find("#define LIONDANCE_SHADOWED\n#define LIONDANCE_TEXTURED\n"),
            std::string::npos);
  EXPECT_EQ(all.back().name, "sky 4 samples");
  EXPECT_NE(all.back().fragment.find("#define LIONDANCE_SAMPLES 4\n"), std::string::npos);
  EXPECT_EQ(skyProgramSource(1).fragment.find("LIONDANCE_SAMPLES "), std::string::npos);
  for (const ProgramSource& p : all) {
    EXPECT_EQ(p.vertex.rfind("#version 330 core\n", 0), 0u) << p.name;
    EXPECT_EQ(p.fragment.rfind("#version 330 core\n", 0), 0u) << p.name;
  }
}

TEST_P(ShadersOnBackend, EveryProgramCompilesAndLinksInEveryVariant) {
  for (int samples : {1, 2, 4, 8}) {
    for (const ProgramSource& source : programSources(samples)) {
      SCOPED_TRACE(source.name);
      GlProgram program;
      try {
        program = linkProgram(source);
      } catch (const std::runtime_error& e) {
        ADD_FAILURE() << e.what();
        continue;
      }
      EXPECT_NE(program.id(), 0u);
      GLint linked = 0;
      glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
      EXPECT_EQ(linked, GL_TRUE);
    }
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_P(ShadersOnBackend, ATypoFailsNamingTheProgramAndTheStage) {
  ProgramSource broken = colorProgramSource(kShadowed);
  broken.fragment += "vec3 typo = vec3(1.0) +;\n";
  try {
    linkProgram(broken);
    FAIL() << "a shader with a syntax error linked";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("does not compile (color shadowed, fragment)"), std::string::npos) << message;
  }
  ProgramSource unlinked = depthProgramSource();
  unlinked.fragment += "void main() {}\n";  // main twice: compiles, does not link (or does not compile)
  EXPECT_THROW(linkProgram(unlinked), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(Offscreen, ShadersOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
