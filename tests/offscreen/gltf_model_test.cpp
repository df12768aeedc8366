// glTF through the thin wrapper: node transforms, base colours and textures,
// flat normals when NORMAL is missing, errors naming the file, and the
// confinement of what a file may name (URIs, declared sizes).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "liondance/base/input_error.h"
#include "liondance/offscreen/model.h"
#include "test_support.h"

namespace liondance {
namespace {

// One triangle (0,0,0) (1,0,0) (0,1,0) under a parent node translated by
// (0, 0, 2) and a child scaled by 3, red material, no NORMAL, no indices.
const char* const kTriangleGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"translation": [0, 0, 2], "children": [1]}, {"scale": [3, 3, 3], "mesh": 0}],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]
})";

TEST(GltfModelValidity, UnreadableFileNamesIt) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "missing.glb").string();
  try {
    loadModel(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
  std::ofstream(dir / "junk.glb") << "not a glb";
  EXPECT_THROW(loadModel((dir / "junk.glb").string()), InputError);
}

TEST(GltfModel, AppliesNodeTransformsAndMaterials) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "tri.gltf") << kTriangleGltf;
  const Model model = loadModel((dir / "tri.gltf").string());
  ASSERT_EQ(model.parts.size(), 1u);
  const MeshPart& part = model.parts[0];
  ASSERT_EQ(part.positions.size(), 3u);
  EXPECT_EQ(part.positions[1], glm::vec3(3.0f, 0.0f, 2.0f));
  EXPECT_EQ(part.positions[2], glm::vec3(0.0f, 3.0f, 2.0f));
  EXPECT_EQ(part.base_color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  ASSERT_EQ(part.normals.size(), 3u);  // flat normals from the winding
  EXPECT_EQ(part.normals[0], glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(part.triangleCount(), 1u);
  EXPECT_FALSE(part.double_sided);  // glTF's default: back faces culled
}

TEST(GltfModel, ReadsDoubleSidedFromTheMaterial) {
  const auto dir = test::scratchDir();
  std::string text = kTriangleGltf;
  const std::string pbr = "\"materials\": [{\"pbrMetallicRoughness\"";
  ASSERT_NE(text.find(pbr), std::string::npos);
  text.replace(text.find(pbr), pbr.size(),
               "\"materials\": [{\"doubleSided\": true, \"pbrMetallicRoughness\"");
  std::ofstream(dir / "two_sided.gltf") << text;
  EXPECT_TRUE(loadModel((dir / "two_sided.gltf").string()).parts.at(0).double_sided);
}

TEST(GltfModel, SavesAndLoadsBack) {
  Model model;
  MeshPart part;
  part.name = "quad";
  part.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  part.normals.assign(4, glm::vec3(0, 0, 1));
  part.indices = {0, 1, 2, 0, 2, 3};
  part.base_color = {0.25f, 0.5f, 0.75f, 1.0f};
  model.parts.push_back(part);
  const auto dir = test::scratchDir();
  const std::string path = (dir / "quad.glb").string();
  saveModel(path, model);
  const Model back = loadModel(path);
  ASSERT_EQ(back.parts.size(), 1u);
  EXPECT_EQ(back.parts[0].positions, part.positions);
  EXPECT_EQ(back.parts[0].normals, part.normals);
  EXPECT_EQ(back.parts[0].indices, part.indices);
  EXPECT_EQ(back.parts[0].base_color, part.base_color);
  EXPECT_FALSE(back.parts[0].double_sided);
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
  model.parts[0].double_sided = true;
  saveModel(path, model);
  EXPECT_TRUE(loadModel(path).parts.at(0).double_sided);
}

// The triangle again, textured: TEXCOORD_0 (0,0) (1,0) (0,1) and a 2x1 PNG,
// left texel sRGB (188, 0, 0), right (0, 188, 0), clamped; @BUFFER@ and
// @IMAGE@ are replaced by each test.
const char* const kTexturedGltf = R"({
  "asset": {"version": "2.0"},
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 1, 1], "baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0, "sampler": 0}],
  "samplers": [{"wrapS": 33071, "wrapT": 33648}],
  "images": [{"uri": "@IMAGE@"}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 1, "byteLength": 24}],
  "buffers": [{"byteLength": 36, "uri": "@BUFFER@"},
              {"byteLength": 24, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/"}]
})";
const char* const kTriangleData =
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
const char* const kTwoTexelPng =
    "data:image/"
    "png;base64,"
    "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAIAAAB7QOjdAAAAD0lEQVR42mPYw8DAsIcBAAXnAXlrZHDNAAAAAElFTkSuQmCC";

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

std::string textured(const std::string& buffer, const std::string& image) {
  return replaced(replaced(kTexturedGltf, "@BUFFER@", buffer), "@IMAGE@", image);
}

/// Loads `text` written as `dir/name`; the InputError's pointer and reason, or "" when it loads.
std::string loadError(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  try {
    loadModel((dir / name).string());
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / name).string());
    return e.pointer() + ": " + e.reason();
  }
  return "";
}

TEST(GltfModel, ReadsTheBaseColourTextureWithItsCoordinates) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "tex.gltf") << textured(kTriangleData, kTwoTexelPng);
  const Model model = loadModel((dir / "tex.gltf").string());
  ASSERT_EQ(model.parts.size(), 1u);
  const MeshPart& part = model.parts[0];
  EXPECT_EQ(part.base_color, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
  ASSERT_EQ(part.uvs.size(), part.positions.size());  // flat normals: one vertex per corner, uvs follow
  EXPECT_EQ(part.uvs[0], glm::vec2(0.0f, 0.0f));
  EXPECT_EQ(part.uvs[1], glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(part.uvs[2], glm::vec2(0.0f, 1.0f));
  ASSERT_TRUE(part.base_color_texture);
  const Texture& t = *part.base_color_texture;
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.height, 1);
  // Stored as encoded (sRGB); the renderer decodes when sampling.
  EXPECT_EQ(t.rgba, (std::vector<std::uint8_t>{188, 0, 0, 255, 0, 188, 0, 255}));
  EXPECT_EQ(t.wrap_s, 33071);
  EXPECT_EQ(t.wrap_t, 33648);
}

TEST(GltfModel, SavingATextureIsRefusedNotDropped) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "tex.gltf") << textured(kTriangleData, kTwoTexelPng);
  EXPECT_THROW(saveModel((dir / "tex.glb").string(), loadModel((dir / "tex.gltf").string())),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "tex.glb"));
}

TEST(GltfModel, ReadsBufferAndImageFilesBesideIt) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "sub");
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(dir / "sub" / "tri.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(tri), sizeof tri);
  EXPECT_EQ(loadError(dir, "files.gltf", textured("sub/../sub/tri.bin", kTwoTexelPng)), "");
  EXPECT_NE(loadError(dir, "missing.gltf", textured("sub/nothing.bin", kTwoTexelPng)), "");
  EXPECT_NE(loadError(dir, "no_image.gltf", textured(kTriangleData, "sub/nothing.png")).find("/images/0"),
            std::string::npos);
}

TEST(GltfModelValidity, TextureErrorsNameTheField) {
  const auto dir = test::scratchDir();
  std::string no_uv = textured(kTriangleData, kTwoTexelPng);
  no_uv = replaced(no_uv, R"(, "TEXCOORD_0": 1)", "");
  EXPECT_EQ(loadError(dir, "no_uv.gltf", no_uv),
            "/meshes/0/primitives/0/attributes: the material has a baseColorTexture but the primitive no "
            "TEXCOORD_0");
  EXPECT_NE(loadError(dir, "texcoord1.gltf",
                      replaced(textured(kTriangleData, kTwoTexelPng), R"("index": 0})",
                               R"("index": 0, "texCoord": 1})"))
                .find("/materials/0/pbrMetallicRoughness/baseColorTexture/texCoord: only TEXCOORD_0"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "not_png.gltf", textured(kTriangleData, "data:image/png;base64,AAAAAAAA"))
                .find("/images/0"),
            std::string::npos);
}

TEST(GltfModelConfinement, UrisMustStayInTheAssetsFolder) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "assets");
  std::filesystem::create_directories(dir / "outside");
  std::ofstream(dir / "outside" / "tri.bin") << std::string(36, '\0');
  std::filesystem::create_directory_symlink(dir / "outside", dir / "assets" / "link");
  const auto assets = dir / "assets";
  const std::string abs = (dir / "outside" / "tri.bin").string();
  const std::pair<std::string, std::string> cases[] = {
      {"../outside/tri.bin", "/buffers/0/uri: \"../outside/tri.bin\": resolves to "},
      {"link/tri.bin", "/buffers/0/uri: \"link/tri.bin\": resolves to "},
      {"%2e%2e/outside/tri.bin", "(once percent-decoded)"},
      {abs, "/buffers/0/uri: \"" + abs + "\": an absolute path"},
      {"http://example.com/tri.bin", "/buffers/0/uri: \"http://example.com/tri.bin\": only data: URIs"},
      {"file:///etc/passwd", "only data: URIs"},
      {"$HOME/tri.bin", "not expanded"},
  };
  for (const auto& [uri, expected] : cases) {
    const std::string error = loadError(assets, "buffer.gltf", textured(uri, kTwoTexelPng));
    EXPECT_NE(error.find(expected), std::string::npos) << uri << " -> " << error;
    const std::string image_error = loadError(assets, "image.gltf", textured(kTriangleData, uri));
    EXPECT_NE(image_error.find("/images/0/uri"), std::string::npos) << uri << " -> " << image_error;
  }
}

TEST(GltfModelConfinement, DeclaredSizesAreCappedBeforeAllocating) {
  const auto dir = test::scratchDir();
  const std::string ok = textured(kTriangleData, kTwoTexelPng);
  EXPECT_NE(loadError(dir, "length.gltf",
                      replaced(ok, R"({"byteLength": 36, "uri")", R"({"byteLength": 1e15, "uri")"))
                .find("/buffers/0/byteLength: declares 1000000000000000 bytes"),
            std::string::npos);
  // Beyond any integer type: named as written, not cast (found by fuzz_model).
  EXPECT_NE(loadError(dir, "huge.gltf",
                      replaced(ok, R"({"byteLength": 36, "uri")", R"({"byteLength": 9e60, "uri")"))
                .find("/buffers/0/byteLength: declares 9e+60 bytes"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "view.gltf",
                      replaced(ok, R"({"buffer": 0, "byteLength": 36})",
                               R"({"buffer": 0, "byteLength": 4294967296000})"))
                .find("/bufferViews/0/byteLength"),
            std::string::npos);
  EXPECT_NE(loadError(dir, "count.gltf",
                      replaced(ok, R"("count": 3, "type": "VEC3")", R"("count": 4000000000, "type": "VEC3")"))
                .find("/accessors/0/count: declares more than the cap of 16777216 elements"),
            std::string::npos);
  // Within the cap but beyond the buffer: refused, not read past.
  EXPECT_NE(loadError(dir, "past.gltf",
                      replaced(ok, R"("count": 3, "type": "VEC3")", R"("count": 300, "type": "VEC3")"))
                .find("accessor reads past its buffer view"),
            std::string::npos);
  // A PNG header declaring 20000x20000 pixels (its data is not there): refused from the header.
  const std::string huge =
      "data:image/"
      "png;base64,"
      "iVBORw0KGgoAAAANSUhEUgAATiAAAE4gCAIAAABsEtFuAAAADElEQVR4nGNgoAwAAABAAAG3NHzvAAAAAElFTkSuQmCC";
  EXPECT_NE(loadError(dir, "huge.gltf", textured(kTriangleData, huge))
                .find("/images/0: the image is 20000x20000 pixels, more than the cap"),
            std::string::npos);
}

// kTriangleGltf's triangle as `primitives` primitives of one mesh, placed
// by `nodes` nodes: nodes x primitives parts from one 36-byte buffer.
std::string reusedTriangle(int nodes, int primitives) {
  std::string prims, node_list, scene;
  for (int p = 0; p < primitives; ++p)
    prims += std::string(p ? "," : "") + R"({"attributes": {"POSITION": 0}})";
  for (int n = 0; n < nodes; ++n) {
    node_list += std::string(n ? "," : "") + R"({"mesh": 0})";
    scene += (n ? "," : "") + std::to_string(n);
  }
  std::string text = kTriangleGltf;
  text = replaced(text, R"("scenes": [{"nodes": [0]}])", R"("scenes": [{"nodes": [)" + scene + "]}]");
  text = replaced(text, R"([{"translation": [0, 0, 2], "children": [1]}, {"scale": [3, 3, 3], "mesh": 0}])",
                  "[" + node_list + "]");
  return replaced(text, R"([{"attributes": {"POSITION": 0}, "material": 0}])", "[" + prims + "]");
}

std::string capError(const std::string& text, const GltfModelCaps& caps) {
  try {
    loadModelFromBytes(text, "reused.gltf", caps);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "reused.gltf");
    return e.pointer() + ": " + e.reason();
  }
  return "";
}

TEST(GltfModelConfinement, PartsPlacedTogetherAreCapped) {
  // Reuse counts: 3 nodes placing a mesh of 2 primitives are 6 parts.
  const Model six = loadModelFromBytes(reusedTriangle(3, 2), "six.gltf");
  EXPECT_EQ(six.parts.size(), 6u);
  // The real cap on parts: 1 100 nodes x 64 primitives of one triangle
  // (a 150 KiB file) would be 70 400 parts.
  EXPECT_NE(
      capError(reusedTriangle(1100, 64), {})
          .find(": the model's parts would hold more than the cap of 65536 parts (primitives) together"),
      std::string::npos);
  // Vertices and triangles, with the caps lowered (the real ones, 2^24,
  // take gigabytes to reach): 40 triangles placed.
  GltfModelCaps caps;
  caps.vertices = 100;
  EXPECT_NE(capError(reusedTriangle(20, 2), caps).find("more than the cap of 100 vertices together"),
            std::string::npos);
  caps = GltfModelCaps{};
  caps.triangles = 30;
  const std::string triangles = capError(reusedTriangle(20, 2), caps);
  EXPECT_NE(
      triangles.find(
          "/meshes/0/primitives/0/indices: the model's parts would hold more than the cap of 30 triangles"),
      std::string::npos)
      << triangles;
  caps.triangles = 40;  // exactly at the cap: loads
  EXPECT_EQ(loadModelFromBytes(reusedTriangle(20, 2), "forty.gltf", caps).parts.size(), 40u);
}

TEST(GltfModelConfinement, TheFileItselfIsCheckedBeforeReading) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "folder.glb");
  try {
    loadModel((dir / "folder.glb").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace liondance
