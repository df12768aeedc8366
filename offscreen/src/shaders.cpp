#include "shaders.h"

#include <stdexcept>

namespace liondance {

namespace {

const char* const kVersion = "#version 330 core\n";

GlShader compile(GLenum type, const std::string& source, const std::string& name) {
  GlShader shader = GlShader::create(type);
  const char* text = source.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile (") + name +
                             (type == GL_VERTEX_SHADER ? ", vertex" : ", fragment") + "): " + log);
  }
  return shader;
}

}  // namespace

ProgramSource colorProgramSource(int variant) {
  std::string defines = kVersion;
  std::string name = "color";
  if (variant & kShadowed) {
    defines += "#define LIONDANCE_SHADOWED\n";
    name += " shadowed";
  }
  if (variant & kTextured) {
    defines += "#define LIONDANCE_TEXTURED\n";
    name += " textured";
  }
  return {name, defines + shader_source::kColorVert, defines + shader_source::kColorFrag};
}

ProgramSource depthProgramSource() {
  return {"depth", kVersion + std::string(shader_source::kColorVert),
          kVersion + std::string(shader_source::kDepthFrag)};
}

ProgramSource skyProgramSource(int samples) {
  std::string fragment = kVersion;
  if (samples > 1) fragment += "#define LIONDANCE_SAMPLES " + std::to_string(samples) + "\n";
  return {"sky " + std::to_string(samples) + (samples == 1 ? " sample" : " samples"),
          kVersion + std::string(shader_source::kSkyVert), fragment + shader_source::kSkyFrag};
}

std::vector<ProgramSource> programSources(int samples) {
  std::vector<ProgramSource> all;
  for (int variant = 0; variant < kColorVariants; ++variant) all.push_back(colorProgramSource(variant));
  all.push_back(depthProgramSource());
  all.push_back(skyProgramSource(samples));
  return all;
}

GlProgram linkProgram(const ProgramSource& source) {
  const GlShader vs = compile(GL_VERTEX_SHADER, source.vertex, source.name);
  const GlShader fs = compile(GL_FRAGMENT_SHADER, source.fragment, source.name);
  GlProgram program = GlProgram::create();
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  glLinkProgram(program.id());
  // Detached, the shaders are deleted with their owners below, not kept
  // alive by the program.
  glDetachShader(program.id(), vs.id());
  glDetachShader(program.id(), fs.id());
  GLint linked = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048];
    glGetProgramInfoLog(program.id(), sizeof log, nullptr, log);
    throw std::runtime_error("shader program does not link (" + source.name + "): " + log);
  }
  return program;
}

}  // namespace liondance
