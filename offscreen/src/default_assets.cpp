#include "default_assets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <glm/geometric.hpp>

namespace liondance {

namespace {

constexpr float kPi = 3.14159265358979f;

void addQuad(MeshPart& part, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  for (const glm::vec3& v : {a, b, c, d}) {
    part.positions.push_back(v);
    part.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) part.indices.push_back(base + i);
}

/// Adds to `part` the side of a cylinder of `radius` about z from z0 to z1,
/// smooth-shaded.
void addCylinderSide(MeshPart& part, int segments, float radius, float z0, float z1) {
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  for (int i = 0; i <= segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i % segments) / static_cast<float>(segments);
    const glm::vec3 n(std::cos(a), std::sin(a), 0.0f);
    part.positions.push_back({radius * n.x, radius * n.y, z0});
    part.normals.push_back(n);
    part.positions.push_back({radius * n.x, radius * n.y, z1});
    part.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const auto b = base + static_cast<std::uint32_t>(2 * i);
    for (std::uint32_t k : {b, b + 2, b + 3, b, b + 3, b + 1}) part.indices.push_back(k);
  }
}

/// The side of a unit cylinder (radius 1, z from 0 to 1), smooth-shaded.
MeshPart cylinderSide(const std::string& name, int segments, glm::vec4 colour) {
  MeshPart part;
  part.name = name;
  part.base_color = colour;
  addCylinderSide(part, segments, 1.0f, 0.0f, 1.0f);
  return part;
}

/// A disc of radius 1 at height z, facing up (+z) or down.
MeshPart disc(const std::string& name, int segments, float z, bool up, glm::vec4 colour) {
  MeshPart part;
  part.name = name;
  part.base_color = colour;
  const glm::vec3 n(0.0f, 0.0f, up ? 1.0f : -1.0f);
  part.positions.push_back({0.0f, 0.0f, z});
  part.normals.push_back(n);
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    part.positions.push_back({std::cos(a), std::sin(a), z});
    part.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(1 + i);
    const auto b = static_cast<std::uint32_t>(1 + (i + 1) % segments);
    part.indices.push_back(0);
    part.indices.push_back(up ? a : b);
    part.indices.push_back(up ? b : a);
  }
  return part;
}

// Base colours are linear RGB (glTF baseColorFactor).

// The stage (../shared/LOOK.md: competition poles are posts painted red with
// round plates on top, standing on a stage floor).
const glm::vec4 kBoardColour{0.24f, 0.13f, 0.065f, 1.0f};  ///< warm varnished wood
const glm::vec4 kSeamColour{0.13f, 0.07f, 0.035f, 1.0f};   ///< the gaps between boards, darker
const glm::vec4 kPostRed{0.50f, 0.04f, 0.03f, 1.0f};
const glm::vec4 kBandGold{0.85f, 0.58f, 0.10f, 1.0f};
const glm::vec4 kPlateColour{0.55f, 0.34f, 0.13f, 1.0f};

/// An axis-aligned rectangle [x0, x1] × [y0, y1] at z = 0 facing +z.
void addFloorRect(MeshPart& part, float x0, float y0, float x1, float y1) {
  addQuad(part, {x0, y0, 0.0f}, {x1, y0, 0.0f}, {x1, y1, 0.0f}, {x0, y1, 0.0f});
}

Model makeGround() {
  // One tile of a board floor, [-1, 1]^2 (2 m x 2 m as the renderer lays
  // it): kFloorBoardRows rows of 2 m boards along x, each row's butt joint
  // at a different place, with thin dark seams between rows and at the
  // joints. The boards and the seams are separate parts and do not overlap
  // (no depth fighting); a board runs on into the next tile.
  MeshPart boards;
  boards.name = "ground";
  boards.base_color = kBoardColour;
  MeshPart seams;
  seams.name = "ground.seams";
  seams.base_color = kSeamColour;
  const float row = 2.0f / static_cast<float>(kFloorBoardRows);
  const float seam = kFloorSeamWidth;  // tile units: 1 = 1 m at the shipped scale
  for (int r = 0; r < kFloorBoardRows; ++r) {
    const float y0 = -1.0f + row * static_cast<float>(r);
    const float next = r + 1 == kFloorBoardRows ? 1.0f : y0 + row, y1 = next - seam;
    addFloorRect(seams, -1.0f, y1, 1.0f, next);
    // One joint per row, at a different place in each.
    const float joint = -1.0f + (2.0f - seam) * std::fmod(0.37f * static_cast<float>(r), 1.0f);
    if (joint > -1.0f) addFloorRect(boards, -1.0f, y0, joint, y1);
    addFloorRect(seams, joint, y0, joint + seam, y1);
    addFloorRect(boards, joint + seam, y0, 1.0f, y1);
  }
  return Model{{boards, seams}};
}

Model makePole() { return makePoleMesh(kPoleSegments); }

Model makeBone() {
  return Model{{cylinderSide("bone", 12, {1.0f, 1.0f, 1.0f, 1.0f}),
                disc("bone_end", 12, 1.0f, true, {1.0f, 1.0f, 1.0f, 1.0f}),
                disc("bone_start", 12, 0.0f, false, {1.0f, 1.0f, 1.0f, 1.0f})}};
}

Model makeLionBody() {
  MeshPart cloth = cylinderSide("cloth", 24, {0.80f, 0.45f, 0.04f, 1.0f});
  cloth.double_sided = true;  // a sheet, as the skinned cloth it lends its colour to
  return Model{{cloth}};
}

/// A (u, v) grid of `nu` × `nv` cells over a smooth surface: `at(u, v)` gives
/// the point and its outward normal for u, v in [0, 1]. Each triangle is wound
/// counter-clockwise seen from its normals' side; degenerate ones (at a
/// sphere's poles) are dropped.
template <typename At>
void addSurface(MeshPart& part, int nu, int nv, At at) {
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      glm::vec3 p, n;
      at(static_cast<float>(i) / static_cast<float>(nu), static_cast<float>(j) / static_cast<float>(nv), p,
         n);
      part.positions.push_back(p);
      part.normals.push_back(glm::normalize(n));
    }
  auto index = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
  auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3 &pa = part.positions[a], &pb = part.positions[b], &pc = part.positions[c];
    const glm::vec3 face = glm::cross(pb - pa, pc - pa);
    if (glm::dot(face, face) < 1e-14f) return;
    const glm::vec3 n = part.normals[a] + part.normals[b] + part.normals[c];
    if (glm::dot(face, n) >= 0.0f) {
      for (std::uint32_t k : {a, b, c}) part.indices.push_back(k);
    } else {
      for (std::uint32_t k : {a, c, b}) part.indices.push_back(k);
    }
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      triangle(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      triangle(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
}

/// The ellipsoid around `c` with semi-axes `r`, between azimuths a0..a1 (about
/// z, from +x) and elevations e0..e1 (radians), smooth-shaded.
void addEllipsoid(MeshPart& part, glm::vec3 c, glm::vec3 r, int nu, int nv, float a0 = 0.0f,
                  float a1 = 2.0f * kPi, float e0 = -0.5f * kPi, float e1 = 0.5f * kPi) {
  addSurface(part, nu, nv, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = a0 + (a1 - a0) * u, e = e0 + (e1 - e0) * v;
    const glm::vec3 d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    p = c + r * d;
    n = d / r;
  });
}

/// Two unit vectors perpendicular to unit `axis` and to each other.
void basis(glm::vec3 axis, glm::vec3& x, glm::vec3& y) {
  const glm::vec3 helper =
      std::abs(axis.z) < 0.9f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  x = glm::normalize(glm::cross(helper, axis));
  y = glm::cross(axis, x);
}

/// A cone from a base circle of `radius` around `base` to `tip`, smooth-shaded
/// side and a flat base.
void addCone(MeshPart& part, glm::vec3 base, glm::vec3 tip, float radius, int segments) {
  const glm::vec3 axis = glm::normalize(tip - base);
  const float slope = radius / glm::length(tip - base);
  glm::vec3 x, y;
  basis(axis, x, y);
  addSurface(part, segments, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u;
    const glm::vec3 out = std::cos(a) * x + std::sin(a) * y;
    p = v < 0.5f ? base + radius * out : tip;
    n = out + slope * axis;
  });
  addSurface(part, segments, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u;
    p = base + (1.0f - v) * radius * (std::cos(a) * x + std::sin(a) * y);
    n = -axis;
  });
}

/// A flat disc of `radius` around `c` facing `normal`.
void addDisc(MeshPart& part, glm::vec3 c, glm::vec3 normal, float radius, int segments) {
  glm::vec3 x, y;
  basis(normal, x, y);
  addSurface(part, segments, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u;
    p = c + (1.0f - v) * radius * (std::cos(a) * x + std::sin(a) * y);
    n = normal;
  });
}

// The lion head's layout (head frame: x right, y forward, z up; metres).
constexpr float kShellZ = 0.06f;                   ///< centre height of the domed shell
const glm::vec3 kShellRadii{0.30f, 0.25f, 0.26f};  ///< its semi-axes
constexpr float kEyeRadius = 0.07f;
constexpr float kLidRadius = 0.079f;

MeshPart headPart(const std::string& name, glm::vec4 colour) {
  MeshPart part;
  part.name = "lion_head." + name;
  part.base_color = colour;
  return part;
}

/// An eyelid around the eye at `c`: the band of a sphere about the x axis
/// from 55° above the forward direction over the top to 200° (behind),
/// leaving the front of the eye open; turned down by kLionEyelidShutDeg it
/// covers the front.
MeshPart eyelid(const std::string& name, glm::vec3 c) {
  MeshPart lid = headPart(name, {0.95f, 0.68f, 0.08f, 1.0f});
  lid.double_sided = true;  // a band: its inside shows past the eye's edge
  const float g0 = 55.0f * kPi / 180.0f, g1 = 200.0f * kPi / 180.0f;
  addSurface(lid, 12, 10, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float b = kPi * u, g = g0 + (g1 - g0) * v;  // b: from +x to -x; g: about x from +y
    const glm::vec3 d(std::cos(b), std::sin(b) * std::cos(g), std::sin(b) * std::sin(g));
    p = c + kLidRadius * d;
    n = d;
  });
  return lid;
}

Model makeLionHead() {
  const glm::vec4 red{0.75f, 0.08f, 0.04f, 1.0f};
  const glm::vec4 gold{0.95f, 0.68f, 0.08f, 1.0f};
  const glm::vec4 white{0.92f, 0.90f, 0.85f, 1.0f};
  Model model;

  // The domed shell, open at the back where the cloth body starts.
  MeshPart shell = headPart("shell", red);
  shell.double_sided = true;  // open at the back: its inside shows there
  addEllipsoid(shell, {0.0f, 0.0f, kShellZ}, kShellRadii, 28, 16, -0.15f * kPi, 1.15f * kPi);
  // The muzzle: the upper lip and nose, forward of the shell's lower half.
  addEllipsoid(shell, {0.0f, 0.17f, -0.05f}, {0.21f, 0.14f, 0.08f}, 20, 10);
  // A snub nose on it.
  addEllipsoid(shell, {0.0f, 0.30f, -0.01f}, {0.07f, 0.04f, 0.04f}, 10, 6);
  model.parts.push_back(shell);

  // The round mirror high on the forehead, on a gold rim, tangent to the dome.
  const float e = 42.0f * kPi / 180.0f;
  const glm::vec3 forehead_normal(0.0f, std::cos(e), std::sin(e));
  const glm::vec3 forehead(0.0f, kShellRadii.y * std::cos(e), kShellZ + kShellRadii.z * std::sin(e));
  // Flat discs on a curved dome: their edges stand off it, so their backs
  // show past the shell's outline from above and behind.
  MeshPart rim = headPart("mirror_rim", gold);
  addDisc(rim, forehead + 0.006f * forehead_normal, forehead_normal, 0.085f, 20);
  rim.double_sided = true;
  model.parts.push_back(rim);
  MeshPart mirror = headPart("mirror", {0.97f, 0.97f, 1.0f, 1.0f});
  addDisc(mirror, forehead + 0.012f * forehead_normal, forehead_normal, 0.062f, 20);
  mirror.double_sided = true;
  model.parts.push_back(mirror);

  // The single horn at the crown, leaning forward.
  MeshPart horn = headPart("horn", gold);
  addCone(horn, {0.0f, -0.02f, kShellZ + 0.23f}, {0.0f, 0.06f, kShellZ + 0.40f}, 0.045f, 12);
  model.parts.push_back(horn);

  // Ears at the sides of the crown.
  MeshPart ears = headPart("ears", {0.85f, 0.20f, 0.06f, 1.0f});
  for (float s : {-1.0f, 1.0f})
    addCone(ears, {s * 0.22f, -0.04f, kShellZ + 0.15f}, {s * 0.36f, -0.08f, kShellZ + 0.30f}, 0.06f, 10);
  model.parts.push_back(ears);

  // Big round eyes with black pupils, and gold brows over them.
  MeshPart eyes = headPart("eyes", white);
  MeshPart pupils = headPart("pupils", {0.02f, 0.02f, 0.02f, 1.0f});
  MeshPart brows = headPart("brows", gold);
  for (const glm::vec3& c : {kLionEyeLeft, kLionEyeRight}) {
    addEllipsoid(eyes, c, glm::vec3(kEyeRadius), 16, 10);
    // A cap on the eye's front, hugging it so that a shut lid hides it.
    addSurface(pupils, 14, 3, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
      const float a = 2.0f * kPi * u, t = 0.46f * (1.0f - v);
      const glm::vec3 d(std::sin(t) * std::cos(a), std::cos(t), std::sin(t) * std::sin(a));
      p = c + (kEyeRadius + 0.0015f) * d;
      n = d;
    });
    addEllipsoid(brows, c + glm::vec3(0.0f, -0.01f, 0.075f), {0.09f, 0.05f, 0.025f}, 12, 6);
  }
  model.parts.push_back(eyes);
  model.parts.push_back(pupils);
  model.parts.push_back(brows);

  // The mouth: the dark inside behind the lips and the upper teeth.
  MeshPart inside = headPart("mouth_inside", {0.25f, 0.02f, 0.02f, 1.0f});
  addEllipsoid(inside, {0.0f, 0.17f, -0.14f}, {0.17f, 0.025f, 0.09f}, 16, 8);
  model.parts.push_back(inside);
  MeshPart teeth = headPart("teeth", white);
  for (int i = 0; i < 6; ++i) {
    const float a = (-0.35f + 0.14f * static_cast<float>(i)) * kPi;
    const glm::vec3 root(0.17f * std::sin(a), 0.17f + 0.12f * std::cos(a), -0.09f);
    addCone(teeth, root, root + glm::vec3(0.0f, 0.0f, -0.045f), 0.018f, 6);
  }
  model.parts.push_back(teeth);

  // Fur along the face's edge: a fluffy white ring around the face, and a
  // gold one around the mouth.
  MeshPart fur = headPart("fur", white);
  addSurface(fur, 64, 8, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u, b = 2.0f * kPi * v;
    const float tuft = 0.035f + 0.012f * std::cos(16.0f * a);
    const glm::vec3 out(std::cos(a), 0.0f, std::sin(a));
    const glm::vec3 centre(0.305f * out.x, 0.03f, kShellZ + 0.265f * out.z);
    const glm::vec3 d = std::cos(b) * out + std::sin(b) * glm::vec3(0.0f, 1.0f, 0.0f);
    p = centre + tuft * d;
    n = d;
  });
  model.parts.push_back(fur);

  // The lower jaw, hinged at the back of the mouth: its underside, the pink
  // tongue on top, teeth and the beard hanging from it.
  MeshPart jaw = headPart("jaw", red);
  addEllipsoid(jaw, {0.0f, 0.14f, -0.15f}, {0.20f, 0.17f, 0.07f}, 20, 8, 0.0f, 2.0f * kPi, -0.5f * kPi, 0.0f);
  MeshPart floor = headPart("jaw.floor", {0.35f, 0.03f, 0.03f, 1.0f});
  addDisc(floor, {0.0f, 0.14f, -0.15f}, {0.0f, 0.0f, 1.0f}, 1.0f, 20);
  for (glm::vec3& p : floor.positions) p = {0.20f * p.x, 0.14f + 0.17f * (p.y - 0.14f), p.z};
  MeshPart tongue = headPart("jaw.tongue", {0.80f, 0.25f, 0.30f, 1.0f});
  addEllipsoid(tongue, {0.0f, 0.11f, -0.15f}, {0.09f, 0.11f, 0.02f}, 14, 4, 0.0f, 2.0f * kPi, 0.0f,
               0.5f * kPi);
  MeshPart jaw_teeth = headPart("jaw.teeth", white);
  for (int i = 0; i < 4; ++i) {
    const float a = (-0.3f + 0.2f * static_cast<float>(i)) * kPi;
    const glm::vec3 root(0.18f * std::sin(a), 0.14f + 0.155f * std::cos(a), -0.15f);
    addCone(jaw_teeth, root, root + glm::vec3(0.0f, 0.0f, 0.045f), 0.016f, 6);
  }
  MeshPart beard = headPart("jaw.beard", white);
  for (int i = 0; i < 7; ++i) {
    const float a = (-0.3f + 0.1f * static_cast<float>(i)) * kPi;
    const glm::vec3 root(0.16f * std::sin(a), 0.14f + 0.13f * std::cos(a), -0.20f);
    addCone(beard, root, root + glm::vec3(0.3f * root.x, 0.03f, -0.13f), 0.03f, 6);
  }
  model.parts.push_back(jaw);
  model.parts.push_back(floor);
  model.parts.push_back(tongue);
  model.parts.push_back(jaw_teeth);
  model.parts.push_back(beard);

  model.parts.push_back(eyelid("eyelid_left", kLionEyeLeft));
  model.parts.push_back(eyelid("eyelid_right", kLionEyeRight));
  return model;
}

// The green (採青, ../shared/LOOK.md: a head of lettuce with a red envelope,
// hung at the highest point), its rod of bamboo and the leaves it is spat out as.
const glm::vec4 kBamboo{0.50f, 0.38f, 0.12f, 1.0f};
const glm::vec4 kBambooNode{0.30f, 0.22f, 0.06f, 1.0f};
const glm::vec4 kCordRed{0.55f, 0.02f, 0.02f, 1.0f};
const glm::vec4 kLeafDark{0.06f, 0.28f, 0.03f, 1.0f};   ///< the bunch's outer leaves
const glm::vec4 kLeafHeart{0.28f, 0.52f, 0.08f, 1.0f};  ///< its pale heart
const glm::vec4 kLeafSpat{0.10f, 0.38f, 0.04f, 1.0f};   ///< a leaf of the spray
const glm::vec4 kEnvelopeRed{0.75f, 0.02f, 0.02f, 1.0f};
const glm::vec4 kEnvelopeGold{0.85f, 0.58f, 0.10f, 1.0f};

/// A unit cylinder (radius 1, z from 0 to 1) with both ends closed.
MeshPart closedCylinder(const std::string& name, int segments, glm::vec4 colour) {
  MeshPart part = cylinderSide(name, segments, colour);
  addDisc(part, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, 1.0f, segments);
  addDisc(part, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 1.0f, segments);
  return part;
}

/// The fractional part of k × step: a fixed, irregular spread per leaf.
float spread(int k, float step) { return std::fmod(step * static_cast<float>(k), 1.0f); }

/// The bunch around its centre at scale 1 (about 0.2 m across): a pale heart
/// of lettuce cupped by ruffled dark outer leaves that open out at the top,
/// and the red envelope with a gold diamond on each face tucked into its
/// bottom, hanging below it (facing ±y).
Model makeGreenBunch() {
  MeshPart heart;
  heart.name = "green.heart";
  heart.base_color = kLeafHeart;
  addEllipsoid(heart, {0.0f, 0.0f, 0.0f}, {0.07f, 0.07f, 0.085f}, 8, 5);
  MeshPart leaves;
  leaves.name = "green.leaves";
  leaves.base_color = kLeafDark;
  leaves.double_sided = true;  // open at the top: their insides show
  constexpr int kOuterLeaves = 8;
  for (int k = 0; k < kOuterLeaves; ++k) {
    const float centre =
        2.0f * kPi * static_cast<float>(k) / kOuterLeaves + 0.25f * std::sin(2.3f * static_cast<float>(k));
    const float radius = 0.095f + 0.012f * spread(k, 0.37f);
    const float e0 = -1.25f, e1 = 0.75f + 0.3f * spread(k, 0.61f);
    addSurface(leaves, 3, 4, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
      const float across = 2.0f * u - 1.0f;
      const float width = 0.45f + 0.55f * std::sin(kPi * (0.15f + 0.85f * v));
      const float a = centre + 0.62f * across * width, e = e0 + (e1 - e0) * v;
      const glm::vec3 d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const float open = std::max(0.0f, v - 0.55f);
      const float r = radius * (1.0f + 0.9f * open * open + 0.05f * std::sin(9.0f * across) * v * v);
      p = r * d - glm::vec3(0.0f, 0.0f, 0.01f);
      n = d;
    });
  }
  MeshPart envelope;
  envelope.name = "green.envelope";
  envelope.base_color = kEnvelopeRed;
  const float x = 0.045f, y = 0.005f, z0 = -0.23f, z1 = -0.06f;
  addQuad(envelope, {-x, -y, z0}, {x, -y, z0}, {x, -y, z1}, {-x, -y, z1});  // front (-y)
  addQuad(envelope, {x, y, z0}, {-x, y, z0}, {-x, y, z1}, {x, y, z1});      // back (+y)
  addQuad(envelope, {x, -y, z0}, {x, y, z0}, {x, y, z1}, {x, -y, z1});      // +x side
  addQuad(envelope, {-x, y, z0}, {-x, -y, z0}, {-x, -y, z1}, {-x, y, z1});  // -x side
  addQuad(envelope, {-x, y, z0}, {x, y, z0}, {x, -y, z0}, {-x, -y, z0});    // bottom
  MeshPart gold;
  gold.name = "green.envelope.gold";
  gold.base_color = kEnvelopeGold;
  const float d = 0.028f, zc = -0.16f, g = y + 0.0008f;
  addQuad(gold, {0.0f, -g, zc - d}, {d, -g, zc}, {0.0f, -g, zc + d}, {-d, -g, zc});
  addQuad(gold, {0.0f, g, zc - d}, {-d, g, zc}, {0.0f, g, zc + d}, {d, g, zc});
  return Model{{heart, leaves, envelope, gold}};
}

/// One leaf of the spray around its centre, 9 cm long (along x) and 5 cm
/// wide, lying in the x-y plane with its edges curled up: unturned, its
/// midrib is 2 mm above its position and its edges 8 mm, so a leaf whose
/// position is on the floor lies on it without fighting it for depth.
Model makeGreenLeaf() {
  MeshPart leaf;
  leaf.name = "green.leaf";
  leaf.base_color = kLeafSpat;
  leaf.double_sided = true;  // a sheet, seen from both sides as it tumbles
  constexpr float kLength = 0.09f, kWidth = 0.05f;
  addSurface(leaf, 2, 2, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float s = 2.0f * v - 1.0f;
    const float half = 0.5f * kWidth * std::pow(std::max(0.0f, std::sin(kPi * u)), 0.7f);
    // The curl goes to nothing at the tips, which are points.
    p = {kLength * (u - 0.5f), s * half, 0.002f + 0.006f * s * s * half / (0.5f * kWidth)};
    n = {0.0f, -0.5f * s, 1.0f};
  });
  return Model{{leaf}};
}

}  // namespace

GreenLook makeGreenLook() {
  GreenLook look;
  look.rod = Model{{closedCylinder("green_rod", 8, kBamboo)}};
  // A node's ends are a 6 mm step round the rod: too small to need caps, and
  // every triangle counts on llvmpipe.
  look.ring = Model{{cylinderSide("green_rod.ring", 6, kBambooNode)}};
  look.cord = Model{{cylinderSide("green_cord", 6, kCordRed)}};
  look.bunch = makeGreenBunch();
  look.leaf = makeGreenLeaf();
  return look;
}

Model makePoleMesh(int segments) {
  // The post: red with gold bands at the foot and under the plate (heights
  // are fractions of the pole's, as the pole is scaled).
  MeshPart post;
  post.name = "pole";
  post.base_color = kPostRed;
  MeshPart bands;
  bands.name = "pole.bands";
  bands.base_color = kBandGold;
  const float top = 1.0f - kPlateThickness;
  const float stripes[] = {0.0f, 0.05f, 0.90f, top};
  for (int i = 0; i + 1 < 4; ++i)
    addCylinderSide(i % 2 == 0 ? bands : post, segments, kPostRadius, stripes[i], stripes[i + 1]);
  // The plate: its rim (gold, from the post's top to z = 1) and its top;
  // seen from below, the top's back face stands for its underside.
  MeshPart rim;
  rim.name = "pole.plate_rim";
  rim.base_color = kBandGold;
  addCylinderSide(rim, segments, 1.0f, top, 1.0f);
  MeshPart plate = disc("plate", segments, 1.0f, true, kPlateColour);
  // Seen from below, the rim's inside and the top's back face show: both
  // sides drawn. The post's ends are hidden (the floor, the plate), so it
  // draws front faces only, as the bands.
  rim.double_sided = plate.double_sided = true;
  return Model{{post, bands, rim, plate}};
}

float plateImpostorRadius(int corners) {
  // A regular n-gon of circumradius R has area (n / 2) R^2 sin(2 pi / n).
  const double n = corners, pi = kPi;
  return static_cast<float>(std::sqrt(pi / (0.5 * n * std::sin(2.0 * pi / n))));
}

Model makePoleImpostor(bool banded, int corners) {
  // Quads across the pole's axis (the post's width), turned by the renderer
  // to face the camera (or the sun), whose edges' normals point left and
  // right and towards the camera (-y), so the shading goes round as on the
  // post; and the plate as a polygon (a fan from its first corner) on top,
  // with the disc's area (plateImpostorRadius).
  if (corners < 3) throw std::invalid_argument("makePoleImpostor: a plate needs 3 corners or more");
  MeshPart post;
  post.name = "pole";
  post.base_color = kPostRed;
  MeshPart bands;
  bands.name = "pole.bands";
  bands.base_color = kBandGold;
  const float top = 1.0f - kPlateThickness;
  auto ribbon = [](MeshPart& part, float z0, float z1) {
    const auto base = static_cast<std::uint32_t>(part.positions.size());
    for (float side : {-1.0f, 1.0f})
      for (float z : {z0, z1}) {
        part.positions.push_back({side * kPostRadius, 0.0f, z});
        part.normals.push_back(glm::normalize(glm::vec3(side, -1.0f, 0.0f)));
      }
    for (std::uint32_t k : {0u, 2u, 3u, 0u, 3u, 1u}) part.indices.push_back(base + k);
  };
  if (banded) {
    ribbon(bands, 0.0f, 0.05f);
    ribbon(post, 0.05f, 0.90f);
    ribbon(bands, 0.90f, top);
  } else {
    ribbon(post, 0.0f, top);
  }
  MeshPart plate;
  plate.name = "plate";
  plate.base_color = kPlateColour;
  plate.double_sided = true;  // its back face stands for the underside, as the full pole's
  const float radius = plateImpostorRadius(corners);
  for (int i = 0; i < corners; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(corners);
    plate.positions.push_back({radius * std::cos(a), radius * std::sin(a), 1.0f});
    plate.normals.push_back({0.0f, 0.0f, 1.0f});
  }
  for (int i = 1; i + 1 < corners; ++i)
    for (int k : {0, i, i + 1}) plate.indices.push_back(static_cast<std::uint32_t>(k));
  Model model;
  model.parts.push_back(post);
  if (banded) model.parts.push_back(bands);
  model.parts.push_back(plate);
  return model;
}

Model makeGroundCoarse() {
  MeshPart boards;
  boards.name = "ground";
  boards.base_color = kBoardColour;
  addFloorRect(boards, -1.0f, -1.0f, 1.0f, 1.0f);
  return Model{{boards}};
}

const std::vector<DefaultAsset>& defaultAssets() {
  static const std::vector<DefaultAsset> assets = {{"ground.glb", &makeGround},
                                                   {"pole.glb", &makePole},
                                                   {"bone.glb", &makeBone},
                                                   {"lion_head.glb", &makeLionHead},
                                                   {"lion_body.glb", &makeLionBody}};
  return assets;
}

std::string defaultAssetsDir() {
  if (const char* dir = std::getenv("LIONDANCE_ASSETS_DIR"); dir && *dir) return dir;
  // Installed: <prefix>/bin/liondance beside <prefix>/share/liondance/assets.
  // The build tree stages the same folder (<build>/share/liondance/assets)
  // for its programs at <build>/cli/, <build>/tests/offscreen/... : the
  // nearest of the executable's folder and its three parents that holds it.
  const std::filesystem::path relative = std::filesystem::path("share") / "liondance" / "assets";
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return relative.string();
  const std::filesystem::path installed = exe.parent_path().parent_path() / relative;
  std::filesystem::path dir = exe.parent_path();
  for (int level = 0; level < 4 && !dir.empty() && dir != dir.root_path(); ++level, dir = dir.parent_path()) {
    const std::filesystem::path candidate = dir / relative;
    if (std::filesystem::is_directory(candidate, error)) return candidate.string();
  }
  return installed.string();
}

}  // namespace liondance
