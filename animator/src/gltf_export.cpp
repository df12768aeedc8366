#include "liondance/animator/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "liondance/animator/lion_parts.h"
#include "liondance/animator/lion_skin.h"
#include "liondance/base/glb_writer.h"
#include "liondance/base/gltf_image.h"

namespace liondance {

namespace {

/// The animator's meshes over the one GLB writer: Model parts, each one mesh
/// with its material (and its texture, embedded once per image).
class GlbBuilder {
 public:
  GlbBuilder() : writer_("liondance animator") {}

  GlbWriter& writer() { return writer_; }

  int material(const std::string& name, const glm::vec4& color, bool double_sided, int texture = -1) {
    GlbMaterial m;
    m.name = name;
    m.base_color = {color.r, color.g, color.b, color.a};
    m.base_color_texture = texture;
    m.double_sided = double_sided;
    return writer_.addMaterial(m);
  }

  int texture(const std::shared_ptr<const Texture>& t) {
    for (const auto& [image, index] : textures_)
      if (image == t.get()) return index;
    const int index = writer_.addTexture(encodePng(t->width, t->height, t->rgba), t->wrap_s, t->wrap_t);
    textures_.emplace_back(t.get(), index);
    return index;
  }

  /// One mesh per part of `model` that has triangles, its vertices moved by
  /// `offset`, its base colour times `tint` (-1 for a part without triangles).
  std::vector<int> meshes(const Model& model, const glm::vec3& offset, const glm::vec4& tint,
                          const std::string& material_suffix) {
    std::vector<int> out;
    for (const MeshPart& part : model.parts) {
      if (part.indices.empty() || part.positions.empty()) {
        out.push_back(-1);
        continue;
      }
      if (part.normals.size() != part.positions.size())
        throw std::invalid_argument("exportGlb: part \"" + part.name + "\" has not one normal per position");
      std::vector<float> positions, normals, uvs;
      for (const glm::vec3& p : part.positions) {
        const glm::vec3 q = p + offset;
        positions.insert(positions.end(), {q.x, q.y, q.z});
      }
      for (const glm::vec3& n : part.normals) normals.insert(normals.end(), {n.x, n.y, n.z});
      const std::size_t count = part.positions.size();
      int texture_index = -1, uv = -1;
      if (part.base_color_texture && part.uvs.size() == count) {
        texture_index = texture(part.base_color_texture);
        for (const glm::vec2& t : part.uvs) uvs.insert(uvs.end(), {t.x, t.y});
        uv = writer_.addFloats(uvs, 2, count, GlbTarget::kVertices, false);
      }
      const int m =
          material(part.name + material_suffix, part.base_color * tint, part.double_sided, texture_index);
      out.push_back(writer_.addMesh(part.name,
                                    writer_.addFloats(positions, 3, count, GlbTarget::kVertices, true),
                                    writer_.addFloats(normals, 3, count, GlbTarget::kVertices, false),
                                    writer_.addIndices(part.indices), m, uv));
    }
    return out;
  }

  int node(const std::string& name, int mesh, const glm::dvec3& scale) {
    GlbNode n;
    n.name = name;
    n.mesh = mesh;
    if (scale != glm::dvec3(1.0)) n.scale = {scale.x, scale.y, scale.z};
    return writer_.addNode(n);
  }

  /// A child of `parent` per mesh of `meshes` (skipping -1), named `prefix`
  /// and the name of its part of `model`.
  void attach(int parent, const Model& model, const std::vector<int>& meshes, const std::string& prefix) {
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      if (meshes[i] < 0) continue;
      const int child = node(prefix + model.parts[i].name, meshes[i], glm::dvec3(1.0));
      writer_.node(parent).children.push_back(child);
    }
  }

 private:
  GlbWriter writer_;
  std::vector<std::pair<const Texture*, int>> textures_;
};

/// Rotation taking +z to unit `dir`, the shorter way round; `previous` keeps
/// the sequence on one hemisphere so that linear blending does not flip.
glm::dquat rotationFromZ(const glm::dvec3& dir, const glm::dquat& previous) {
  const glm::dvec3 z(0, 0, 1);
  const double c = glm::dot(z, dir);
  glm::dquat q;
  if (c < -1.0 + 1e-9) {
    q = glm::angleAxis(3.14159265358979323846, glm::dvec3(1, 0, 0));
  } else {
    const glm::dvec3 axis = glm::cross(z, dir);
    q = glm::normalize(glm::dquat(1.0 + c, axis.x, axis.y, axis.z));
  }
  if (glm::dot(q, previous) < 0) q = -q;
  return q;
}

void push(std::vector<float>& out, const glm::dvec3& v) {
  out.push_back(static_cast<float>(v.x));
  out.push_back(static_cast<float>(v.y));
  out.push_back(static_cast<float>(v.z));
}
void push(std::vector<float>& out, const glm::dquat& q) {
  for (double c : {q.x, q.y, q.z, q.w}) out.push_back(static_cast<float>(c));
}

/// The cylinder from `a` to `b` of `radius`: rotation from z, hemisphere kept by `previous`.
Trs segment(const glm::dvec3& a, const glm::dvec3& b, double radius, const glm::dquat& previous) {
  const glm::dvec3 v = b - a;
  const double l = glm::length(v);
  Trs t;
  t.translation = a;
  t.rotation = l > 0.0 ? rotationFromZ(v / l, previous) : previous;
  t.scale = {radius, radius, l};
  return t;
}

/// The green's nodes (gltf_export.h): the stand, the cord, the bunch and the leaves.
void exportGreen(GlbBuilder& b, const Motion& motion, const GreenLook& look,
                 const std::function<void(int, const char*, const std::vector<float>&, int)>& channel,
                 std::vector<int>& children) {
  GlbWriter& w = b.writer();
  const auto placed = [&](const std::string& name, const Trs& t) {
    const int n = b.node(name, -1, glm::dvec3(1.0));
    GlbNode& node = w.node(n);
    node.translation = {t.translation.x, t.translation.y, t.translation.z};
    const glm::dquat q = glm::normalize(t.rotation);
    if (q != glm::dquat(1.0, 0.0, 0.0, 0.0)) node.rotation = {q.x, q.y, q.z, q.w};
    if (t.scale != glm::dvec3(1.0)) node.scale = {t.scale.x, t.scale.y, t.scale.z};
    children.push_back(n);
    return n;
  };
  // Meshes are made on first use: the validator warns of unused ones.
  std::vector<int> rod_meshes, ring_meshes, cord_meshes, bunch_meshes, leaf_meshes;
  const auto meshes = [&](std::vector<int>& made, const Model& model) -> const std::vector<int>& {
    if (made.empty() && !model.parts.empty()) made = b.meshes(model, glm::vec3(0.0f), glm::vec4(1.0f), "");
    return made;
  };

  if (motion.green_rod) {
    int rings = 0;
    for (const GreenStandPiece& piece : greenStand(*motion.green_rod, look)) {
      const bool ring = piece.kind == GreenStandPiece::kRing;
      const std::string name = piece.kind == GreenStandPiece::kRod ? "green_rod"
                               : ring ? "green_rod.ring." + std::to_string(rings++)
                                      : "green_rod.arm";
      const int n = placed(name, piece.trs);
      const Model& model = ring ? look.ring : look.rod;
      b.attach(n, model, meshes(ring ? ring_meshes : rod_meshes, model), name + "/");
    }
  }

  bool any_green = false, any_cord = false;
  std::size_t leaves = 0;
  for (const MotionFrame& f : motion.frames) {
    if (f.green) {
      any_green = true;
      any_cord = any_cord || (motion.green_rod && f.green->on_rod);
    }
    leaves = std::max(leaves, f.leaves.size());
  }

  // Animated TRS of a node over the frames: `at(f)` the frame's transform, or
  // none where the piece is absent, there drawn at scale 0 with the nearest
  // pose it has (the last one before, else the first one after).
  const auto animated = [&](const std::string& name,
                            const std::function<std::optional<Trs>(std::size_t)>& at) {
    const std::size_t frames = motion.frames.size();
    std::vector<std::optional<Trs>> poses(frames);
    std::optional<Trs> first;
    for (std::size_t i = 0; i < frames; ++i) {
      poses[i] = at(i);
      if (poses[i] && !first) first = poses[i];
    }
    std::vector<float> t, r, sc;
    Trs last = first.value_or(Trs{});
    glm::dquat previous(1.0, 0.0, 0.0, 0.0);
    for (std::size_t i = 0; i < frames; ++i) {
      Trs now = last;
      if (poses[i]) {
        now = *poses[i];
        last = now;
      } else {
        now.scale = glm::dvec3(0.0);
      }
      glm::dquat q = glm::normalize(now.rotation);
      if (glm::dot(q, previous) < 0) q = -q;
      previous = q;
      push(t, now.translation);
      push(r, q);
      push(sc, now.scale);
    }
    const int n = b.node(name, -1, glm::dvec3(1.0));
    channel(n, "translation", t, 3);
    channel(n, "rotation", r, 4);
    channel(n, "scale", sc, 3);
    children.push_back(n);
    return n;
  };

  if (any_cord) {
    glm::dquat previous(1.0, 0.0, 0.0, 0.0);
    const int n = animated("green_cord", [&](std::size_t i) -> std::optional<Trs> {
      const MotionFrame& f = motion.frames[i];
      const Trs cord = greenCord(*motion.green_rod, f.green ? &*f.green : nullptr, look, previous);
      previous = cord.rotation;
      return cord;
    });
    b.attach(n, look.cord, meshes(cord_meshes, look.cord), "green_cord/");
  }
  if (any_green) {
    const int n = animated("green", [&](std::size_t i) -> std::optional<Trs> {
      const MotionFrame& f = motion.frames[i];
      if (!f.green) return std::nullopt;
      return greenBunch(*f.green);
    });
    b.attach(n, look.bunch, meshes(bunch_meshes, look.bunch), "green/");
  }
  for (std::size_t k = 0; k < leaves; ++k) {
    const std::string name = "green.leaf." + std::to_string(k);
    const int n = animated(name, [&](std::size_t i) -> std::optional<Trs> {
      const MotionFrame& f = motion.frames[i];
      if (k >= f.leaves.size()) return std::nullopt;
      return greenLeaf(f.leaves[k]);
    });
    b.attach(n, look.leaf, meshes(leaf_meshes, look.leaf), name + "/");
  }
}

}  // namespace

glm::dmat4 Trs::matrix() const {
  return glm::scale(glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation), scale);
}

std::vector<GreenStandPiece> greenStand(const GreenRod& rod, const GreenLook& look) {
  std::vector<GreenStandPiece> out;
  const glm::dvec3 axis = rod.tip - rod.base;
  const double length = glm::length(axis);
  if (length < 1e-6) return out;
  const glm::dquat identity(1.0, 0.0, 0.0, 0.0);
  out.push_back({GreenStandPiece::kRod, segment(rod.base, rod.tip, look.rod_radius, identity)});
  if (look.ring_spacing > 0.0) {
    const glm::dvec3 along = axis / length;
    for (double s = look.ring_spacing; s < length - 0.5 * look.ring_spacing; s += look.ring_spacing) {
      const glm::dvec3 c = rod.base + s * along;
      out.push_back(
          {GreenStandPiece::kRing, segment(c - 0.5 * look.ring_length * along,
                                           c + 0.5 * look.ring_length * along, look.ring_radius, identity)});
    }
  }
  const glm::dvec3 top = greenCordTop(rod);
  if (top != rod.tip)
    out.push_back({GreenStandPiece::kArm, segment(rod.tip, top, look.arm_radius, identity)});
  return out;
}

glm::dvec3 greenCordTop(const GreenRod& rod) {
  const glm::dvec3 above(rod.hang.x, rod.hang.y, rod.tip.z);
  return glm::length(above - rod.tip) > 0.02 ? above : rod.tip;
}

Trs greenCord(const GreenRod& rod, const GreenPose* green, const GreenLook& look,
              const glm::dquat& previous) {
  if (!green || !green->on_rod) {
    Trs none;
    none.translation = greenCordTop(rod);
    none.rotation = previous;
    none.scale = glm::dvec3(0.0);
    return none;
  }
  const glm::dvec3 tied =
      green->position + green->rotation * glm::dvec3(0.0, 0.0, look.bunch_top * green->scale);
  Trs cord = segment(greenCordTop(rod), tied, look.cord_radius, previous);
  if (cord.scale.z < 1e-6) cord.scale = glm::dvec3(0.0);
  return cord;
}

Trs greenBunch(const GreenPose& green) {
  Trs t;
  t.translation = green.position;
  t.rotation = glm::normalize(green.rotation);
  t.scale = glm::dvec3(std::max(green.scale, 0.0));
  return t;
}

Trs greenLeaf(const LeafPose& leaf) {
  Trs t;
  t.translation = leaf.position;
  t.rotation = glm::normalize(leaf.rotation);
  return t;
}

void exportGlb(const std::string& path, const Scene& scene, const Motion& motion, const ExportLook& look) {
  if (motion.frames.empty()) throw std::runtime_error("cannot export a motion without frames to " + path);
  GlbBuilder b;
  GlbWriter& w = b.writer();

  // The motion is z up; glTF is y up: one root turns the whole scene.
  GlbNode root;
  root.name = "liondance";
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  const int root_node = w.addNode(root);
  std::vector<int> children;

  // The poles as the renderer lays them: the unit pole scaled to radius and height.
  const std::vector<int> pole_meshes = b.meshes(look.pole, glm::vec3(0.0f), glm::vec4(1.0f), "");
  for (std::size_t i = 0; i < scene.poles.size(); ++i) {
    const Pole& p = scene.poles[i];
    const int n = b.node("pole." + std::to_string(i), -1, {p.radius, p.radius, p.height});
    w.node(n).translation = {p.x, p.y, 0.0};
    b.attach(n, look.pole, pole_meshes, w.node(n).name + "/");
    children.push_back(n);
  }

  // The floor, tile by tile as the renderer lays it.
  if (!look.ground_tiles.empty()) {
    const std::vector<int> ground_meshes = b.meshes(look.ground, glm::vec3(0.0f), glm::vec4(1.0f), "");
    for (std::size_t i = 0; i < look.ground_tiles.size(); ++i) {
      const ExportLook::Tile& tile = look.ground_tiles[i];
      const int n = b.node("ground." + std::to_string(i), -1, {tile.half.x, tile.half.y, 1.0});
      w.node(n).translation = {tile.centre.x, tile.centre.y, 0.0};
      b.attach(n, look.ground, ground_meshes, w.node(n).name + "/");
      children.push_back(n);
    }
  }

  const std::size_t frames = motion.frames.size();
  std::vector<float> times;
  for (const MotionFrame& f : motion.frames) times.push_back(static_cast<float>(f.time));
  const int time_accessor = w.addFloats(times, 1, frames, GlbTarget::kNone, true);

  const int animation = w.addAnimation("lion_dance");
  // The node's rest value is the first frame's.
  const auto channel = [&](int node, const char* path_name, const std::vector<float>& values,
                           int components) {
    w.addChannel(animation, node, path_name, time_accessor,
                 w.addFloats(values, components, frames, GlbTarget::kNone, false));
    GlbNode& n = w.node(node);
    std::vector<double> rest(values.begin(), values.begin() + components);
    if (std::string(path_name) == "translation")
      n.translation = rest;
    else if (std::string(path_name) == "rotation")
      n.rotation = rest;
    else
      n.scale = rest;
  };

  // The limbs: bone.glb between the joints, tinted per dancer (lion_parts.h).
  const char* dancer_names[2] = {"head", "tail"};
  const glm::vec4 tints[2] = {kHeadDancerTint, kTailDancerTint};
  for (int d = 0; d < 2; ++d) {
    const auto pose = [&](const MotionFrame& f) -> const DancerPose& { return d == 0 ? f.head : f.tail; };
    for (int j = 0; j < kJointCount; ++j) {
      std::vector<float> t;
      for (const MotionFrame& f : motion.frames) push(t, pose(f).joints[static_cast<std::size_t>(j)]);
      // The joints carry the motion's numbers; the renderer draws no joints.
      const int n = b.node(std::string(dancer_names[d]) + "." + kJointNames[static_cast<std::size_t>(j)], -1,
                           glm::dvec3(1.0));
      channel(n, "translation", t, 3);
      children.push_back(n);
    }
    const std::vector<int> bone_meshes =
        b.meshes(look.bone, glm::vec3(0.0f), tints[d], std::string(".") + dancer_names[d]);
    for (const Bone& bone : kBones) {
      if (isCoveredLegBone(bone)) continue;  // the trousers and shoes below
      std::vector<float> t, r, sc;
      glm::dquat previous(1, 0, 0, 0);
      const double radius = dancerBoneRadius(bone);
      for (const MotionFrame& f : motion.frames) {
        const auto& j = pose(f).joints;
        const glm::dvec3 v = j[bone.child] - j[bone.parent];
        const double l = glm::length(v);
        // A bone of no length is not drawn (as the renderer skips it): scale 0, the last turn.
        if (l >= 1e-6) previous = rotationFromZ(v / l, previous);
        push(t, j[bone.parent]);
        push(r, previous);
        push(sc, l >= 1e-6 ? glm::dvec3(radius, radius, l) : glm::dvec3(0.0));
      }
      const int n = b.node(
          std::string(dancer_names[d]) + "." + kJointNames[bone.parent] + "-" + kJointNames[bone.child], -1,
          glm::dvec3(1.0));
      channel(n, "translation", t, 3);
      channel(n, "rotation", r, 4);
      channel(n, "scale", sc, 3);
      b.attach(n, look.bone, bone_meshes, w.node(n).name + "/");
      children.push_back(n);
    }
  }

  // The lion's head: its still parts under the animated head node, each
  // moving group under a hinge node at its pivot (lion_parts.h).
  {
    std::vector<float> t, r;
    glm::dquat previous(1, 0, 0, 0);
    for (const MotionFrame& f : motion.frames) {
      push(t, f.lion_head.position);
      previous = glm::dot(f.lion_head.rotation, previous) < 0 ? -f.lion_head.rotation : f.lion_head.rotation;
      push(r, glm::normalize(previous));
    }
    const int head = b.node("lion_head", -1, glm::dvec3(1.0));
    channel(head, "translation", t, 3);
    channel(head, "rotation", r, 4);
    children.push_back(head);

    Model groups[4];  // by LionHeadPart
    for (const MeshPart& part : look.head.parts)
      groups[static_cast<int>(lionHeadPart(part.name))].parts.push_back(part);
    b.attach(head, groups[0], b.meshes(groups[0], glm::vec3(0.0f), glm::vec4(1.0f), ""), "");
    const std::pair<LionHeadPart, const char*> moving[] = {
        {LionHeadPart::kJaw, "lion_head.jaw_hinge"},
        {LionHeadPart::kEyelidLeft, "lion_head.eyelid_left_hinge"},
        {LionHeadPart::kEyelidRight, "lion_head.eyelid_right_hinge"}};
    for (const auto& [part, name] : moving) {
      const Model& group = groups[static_cast<int>(part)];
      if (group.parts.empty()) continue;
      const glm::dvec3 pivot = lionHeadHinge(part, 0.0, 0.0).pivot;
      std::vector<float> turn;
      for (const MotionFrame& f : motion.frames) {
        const LionHeadHinge h = lionHeadHinge(part, f.lion_head.jaw, f.lion_head.eyelids);
        push(turn, glm::angleAxis(glm::radians(h.degrees), glm::dvec3(1, 0, 0)));
      }
      const int n = b.node(name, -1, glm::dvec3(1.0));
      w.node(n).translation = {pivot.x, pivot.y, pivot.z};
      channel(n, "rotation", turn, 4);
      b.attach(n, group, b.meshes(group, -glm::vec3(pivot), glm::vec4(1.0f), ""), "");
      w.node(head).children.push_back(n);
    }
  }
  // The lion's skinned meshes (lion_skin.h, as the renderer draws them):
  // one joint node per skin joint under the root, animated by translation and
  // rotation; the meshes in their bind pose, in glTF's y-up space, on root
  // nodes of their own (glTF ignores a skinned node's parents).
  std::vector<int> scene_nodes{root_node};
  {
    const LionSkin skin = lionSkin(motion.frames.front(), lionScale(scene.dancer.leg_length));
    const std::size_t joints = skin.joints.size();
    std::vector<std::vector<float>> t(joints), r(joints);
    std::vector<glm::dquat> previous(joints, glm::dquat(1, 0, 0, 0));
    for (const MotionFrame& f : motion.frames) {
      const std::vector<glm::dmat4> world = lionJointTransforms(skin, f);
      for (std::size_t j = 0; j < joints; ++j) {
        glm::dquat q = glm::normalize(glm::quat_cast(glm::dmat3(world[j])));
        if (glm::dot(q, previous[j]) < 0) q = -q;
        previous[j] = q;
        push(t[j], glm::dvec3(world[j][3]));
        push(r[j], q);
      }
    }
    std::vector<int> joint_nodes;
    const glm::dmat4 up = glm::rotate(glm::dmat4(1.0), -3.14159265358979323846 / 2, glm::dvec3(1, 0, 0));
    std::vector<float> inverse_bind;
    for (std::size_t j = 0; j < joints; ++j) {
      const int n = b.node(skin.joints[j], -1, glm::dvec3(1.0));
      channel(n, "translation", t[j], 3);
      channel(n, "rotation", r[j], 4);
      children.push_back(n);
      joint_nodes.push_back(n);
      const glm::mat4 ibm(glm::inverse(up * skin.bind[j]));
      inverse_bind.insert(inverse_bind.end(), glm::value_ptr(ibm), glm::value_ptr(ibm) + 16);
    }
    const int skin_index = w.addSkin("lion", joint_nodes, w.addMatrices(inverse_bind));
    // The cloth and the trousers in the fur colour, as the renderer draws them.
    int materials[4];
    for (LionMaterial m :
         {LionMaterial::kCloth, LionMaterial::kFringe, LionMaterial::kTrousers, LionMaterial::kShoes}) {
      const std::array<float, 4> c = lionMaterialColor(m);
      const bool fur = m == LionMaterial::kCloth || m == LionMaterial::kTrousers;
      materials[static_cast<int>(m)] =
          b.material(lionMaterialName(m), fur ? look.fur : glm::vec4(c[0], c[1], c[2], c[3]),
                     lionMaterialDoubleSided(m));
    }
    const glm::dmat3 up3(up);
    for (const SkinnedMesh& mesh : skin.meshes) {
      if (mesh.positions.empty()) continue;
      std::vector<float> positions, normals, weights;
      std::vector<std::uint16_t> joint_indices;
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        push(positions, up3 * glm::dvec3(mesh.positions[v]));
        push(normals, up3 * glm::dvec3(mesh.normals[v]));
        // glTF: a joint whose weight is zero is written as 0 (the validator warns otherwise).
        for (std::size_t k = 0; k < mesh.joints[v].size(); ++k)
          joint_indices.push_back(mesh.weights[v][k] == 0.0f ? std::uint16_t{0} : mesh.joints[v][k]);
        weights.insert(weights.end(), mesh.weights[v].begin(), mesh.weights[v].end());
      }
      const std::size_t count = mesh.positions.size();
      const int m = w.addSkinnedMesh(mesh.name, w.addFloats(positions, 3, count, GlbTarget::kVertices, true),
                                     w.addFloats(normals, 3, count, GlbTarget::kVertices, false),
                                     w.addIndices(mesh.indices), materials[static_cast<int>(mesh.material)],
                                     w.addJoints(joint_indices),
                                     w.addFloats(weights, 4, count, GlbTarget::kVertices, false));
      GlbNode node;
      node.name = mesh.name;
      node.mesh = m;
      node.skin = skin_index;
      scene_nodes.push_back(w.addNode(node));
    }
  }

  exportGreen(b, motion, look.green, channel, children);

  w.node(root_node).children = children;
  w.addScene(motion.scene, scene_nodes);
  w.save(path);
}

}  // namespace liondance
