#include "liondance/animator/gltf_export.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "liondance/animator/lion_skin.h"
#include "liondance/base/glb_writer.h"

namespace liondance {

namespace {

/// The animator's meshes over the one GLB writer: flat-shaded boxes.
class GlbBuilder {
 public:
  GlbBuilder() : writer_("liondance animator") {}

  GlbWriter& writer() { return writer_; }

  int material(const std::string& name, double r, double g, double b) {
    GlbMaterial m;
    m.name = name;
    m.base_color = {r, g, b, 1.0};
    return writer_.addMaterial(m);
  }

  /// A box from (−½, y0, −½) to (½, y0 + 1, ½), with flat normals.
  int box(const std::string& name, int material_index, float y0) {
    std::vector<float> positions, normals;
    std::vector<std::uint16_t> index;
    const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& axis : n) {
      // Tangents with tu × tv = n, so that every face winds counter-clockwise seen from outside.
      const float tu[3] = {axis[0] != 0 ? 0.0f : 1.0f, axis[0] != 0 ? 1.0f : 0.0f, 0.0f};
      const float tv[3] = {axis[1] * tu[2] - axis[2] * tu[1], axis[2] * tu[0] - axis[0] * tu[2],
                           axis[0] * tu[1] - axis[1] * tu[0]};
      const auto base = static_cast<std::uint16_t>(positions.size() / 3);
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        for (int k = 0; k < 3; ++k) {
          float p = 0.5f * (axis[k] + c[0] * tu[k] + c[1] * tv[k]);
          if (k == 1) p += y0;
          positions.push_back(p);
          normals.push_back(axis[k]);
        }
      }
      for (int k : {0, 1, 2, 0, 2, 3}) index.push_back(static_cast<std::uint16_t>(base + k));
    }
    const int p = writer_.addFloats(positions, 3, 24, GlbTarget::kVertices, true);
    const int nrm = writer_.addFloats(normals, 3, 24, GlbTarget::kVertices, false);
    const int i = writer_.addIndices(index);
    return writer_.addMesh(name, p, nrm, i, material_index);
  }

  int node(const std::string& name, int mesh, const glm::dvec3& scale) {
    GlbNode n;
    n.name = name;
    n.mesh = mesh;
    if (scale != glm::dvec3(1.0)) n.scale = {scale.x, scale.y, scale.z};
    return writer_.addNode(n);
  }

 private:
  GlbWriter writer_;
};

/// Rotation taking +y to unit `dir`, the shorter way round; `previous` keeps
/// the sequence on one hemisphere so that linear blending does not flip.
glm::dquat rotationFromY(const glm::dvec3& dir, const glm::dquat& previous) {
  const glm::dvec3 y(0, 1, 0);
  const double c = glm::dot(y, dir);
  glm::dquat q;
  if (c < -1.0 + 1e-9) {
    q = glm::angleAxis(3.14159265358979323846, glm::dvec3(0, 0, 1));
  } else {
    const glm::dvec3 axis = glm::cross(y, dir);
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

}  // namespace

void exportGlb(const std::string& path, const Scene& scene, const Motion& motion) {
  if (motion.frames.empty()) throw std::runtime_error("cannot export a motion without frames to " + path);
  GlbBuilder b;
  const double k = scene.dancer.leg_length / 0.95;
  const int m_head = b.material("head_dancer", 0.8f, 0.12f, 0.1f);
  const int m_tail = b.material("tail_dancer", 0.9f, 0.7f, 0.1f);
  const int m_lion = b.material("lion_head", 0.95f, 0.25f, 0.05f);
  const int m_pole = b.material("pole", 0.45f, 0.3f, 0.18f);
  const int bone_mesh[2] = {b.box("head_dancer_bone", m_head, 0.0f), b.box("tail_dancer_bone", m_tail, 0.0f)};
  const int lion_mesh = b.box("lion_head", m_lion, -0.5f);
  const int m_lid = b.material("lion_eyelids", 0.95f, 0.78f, 0.2f);
  const int jaw_mesh = b.box("lion_jaw", m_lion, -0.5f);
  const int lid_mesh = b.box("lion_eyelids", m_lid, -0.5f);
  const int pole_mesh = b.box("pole", m_pole, -0.5f);

  // The motion is z up; glTF is y up: one root turns the whole scene.
  GlbNode root;
  root.name = "liondance";
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  GlbWriter& w = b.writer();
  const int root_node = w.addNode(root);
  std::vector<int> children;

  for (std::size_t i = 0; i < scene.poles.size(); ++i) {
    const Pole& p = scene.poles[i];
    const int n = b.node("pole." + std::to_string(i), pole_mesh, {2 * p.radius, p.height, 2 * p.radius});
    // The box mesh's long axis is y; the pole stands along z.
    w.node(n).rotation = {std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
    w.node(n).translation = {p.x, p.y, 0.5 * p.height};
    children.push_back(n);
  }

  const std::size_t frames = motion.frames.size();
  std::vector<float> times;
  for (const MotionFrame& f : motion.frames) times.push_back(static_cast<float>(f.time));
  const int time_accessor = w.addFloats(times, 1, frames, GlbTarget::kNone, true);

  const int animation = w.addAnimation("lion_dance");
  // Channels of 3 components are translations, of 4 rotations; the node's
  // rest value is the first frame's.
  const auto channel = [&](int node, const char* path_name, const std::vector<float>& values,
                           int components) {
    w.addChannel(animation, node, path_name, time_accessor,
                 w.addFloats(values, components, frames, GlbTarget::kNone, false));
    GlbNode& n = w.node(node);
    if (components == 3)
      n.translation = {values[0], values[1], values[2]};
    else
      n.rotation = {values[0], values[1], values[2], values[3]};
  };

  const char* dancer_names[2] = {"head", "tail"};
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
    for (const Bone& bone : kBones) {
      if (isCoveredLegBone(bone)) continue;  // the trousers and shoes below
      std::vector<float> t, r;
      glm::dquat previous(1, 0, 0, 0);
      const auto& j0 = pose(motion.frames.front()).joints;
      const double length = glm::length(j0[bone.child] - j0[bone.parent]);
      for (const MotionFrame& f : motion.frames) {
        const auto& j = pose(f).joints;
        const glm::dvec3 v = j[bone.child] - j[bone.parent];
        const double l = glm::length(v);
        previous = rotationFromY(l > 1e-12 ? v / l : glm::dvec3(0, 1, 0), previous);
        push(t, j[bone.parent]);
        push(r, previous);
      }
      const int n = b.node(
          std::string(dancer_names[d]) + "." + kJointNames[bone.parent] + "-" + kJointNames[bone.child],
          bone_mesh[d], {0.045 * k, length, 0.045 * k});
      channel(n, "translation", t, 3);
      channel(n, "rotation", r, 4);
      children.push_back(n);
    }
  }

  {
    std::vector<float> t, r;
    glm::dquat previous(1, 0, 0, 0);
    for (const MotionFrame& f : motion.frames) {
      push(t, f.lion_head.position);
      previous = glm::dot(f.lion_head.rotation, previous) < 0 ? -f.lion_head.rotation : f.lion_head.rotation;
      push(r, glm::normalize(previous));
    }
    const int n = b.node("lion_head", lion_mesh, glm::dvec3(0.6, 0.7, 0.5) * k);
    channel(n, "translation", t, 3);
    channel(n, "rotation", r, 4);
    children.push_back(n);

    // The expression, in the head's own (unit box) frame, +y ahead, z up:
    // the jaw hinges down under the front by up to kJawOpenDeg; the lids
    // close over the front of the eyes by growing down from the brow.
    constexpr double kJawOpenDeg = 35.0;
    std::vector<float> jaw, lids;
    for (const MotionFrame& f : motion.frames) {
      push(jaw, glm::angleAxis(-f.lion_head.jaw * kJawOpenDeg * 3.14159265358979323846 / 180.0,
                               glm::dvec3(1, 0, 0)));
      push(lids, glm::dvec3(0.7, 0.04, 0.02 + 0.3 * f.lion_head.eyelids));
    }
    const int jaw_node = b.node("lion_head.jaw", jaw_mesh, {0.8, 0.5, 0.12});
    w.node(jaw_node).translation = {0.0, 0.25, -0.5};
    channel(jaw_node, "rotation", jaw, 4);
    const int lid_node = b.node("lion_head.eyelids", lid_mesh, {1.0, 1.0, 1.0});
    w.node(lid_node).translation = {0.0, 0.52, 0.3};
    w.addChannel(animation, lid_node, "scale", time_accessor,
                 w.addFloats(lids, 3, frames, GlbTarget::kNone, false));
    w.node(lid_node).scale = {lids[0], lids[1], lids[2]};
    w.node(n).children = {jaw_node, lid_node};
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
    int materials[4];
    for (LionMaterial m :
         {LionMaterial::kCloth, LionMaterial::kFringe, LionMaterial::kTrousers, LionMaterial::kShoes}) {
      const std::array<float, 4> c = lionMaterialColor(m);
      materials[static_cast<int>(m)] = b.material(lionMaterialName(m), c[0], c[1], c[2]);
    }
    const glm::dmat3 up3(up);
    for (const SkinnedMesh& mesh : skin.meshes) {
      if (mesh.positions.empty()) continue;
      std::vector<float> positions, normals, weights;
      std::vector<std::uint16_t> joint_indices;
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        push(positions, up3 * glm::dvec3(mesh.positions[v]));
        push(normals, up3 * glm::dvec3(mesh.normals[v]));
        joint_indices.insert(joint_indices.end(), mesh.joints[v].begin(), mesh.joints[v].end());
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

  w.node(root_node).children = children;
  w.addScene(motion.scene, scene_nodes);
  w.save(path);
}

}  // namespace liondance
