#pragma once
// What the renderer and the glTF export both draw, and how it moves, so the
// two cannot drift: the lion head's moving parts (found by part name in the
// head's mesh, lion_head.glb or the scene's own) and the dancers' limbs.
// Part of the animator's contract (offscreen includes it).

#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "liondance/animator/motion.h"

namespace liondance {

// The moving parts of the lion's head, found by the start of their part names
// (MeshPart::name), in the head's frame (x right, y forward, z up, metres):
// - the lower jaw ("lion_head.jaw", "lion_head.jaw.tongue", ...) turns about
//   the hinge line through kLionJawHinge along +x by -jaw × kLionJawOpenDeg
//   (its front goes down; jaw 0 is shut, as modelled);
// - each eyelid ("lion_head.eyelid_left", "lion_head.eyelid_right") turns
//   about the line through its eye's centre along +x by -eyelids ×
//   kLionEyelidShutDeg (the lid comes forward and down over the eye; 0 is
//   open, as modelled).
inline constexpr char kLionJawPart[] = "lion_head.jaw";
inline constexpr char kLionEyelidLeftPart[] = "lion_head.eyelid_left";
inline constexpr char kLionEyelidRightPart[] = "lion_head.eyelid_right";
inline const glm::vec3 kLionJawHinge{0.0f, -0.03f, -0.15f};
inline const glm::vec3 kLionEyeLeft{-0.125f, 0.205f, 0.09f};
inline const glm::vec3 kLionEyeRight{0.125f, 0.205f, 0.09f};
constexpr float kLionJawOpenDeg = 35.0f;
constexpr float kLionEyelidShutDeg = 135.0f;

/// Which way a part of the head moves.
enum class LionHeadPart { kStill, kJaw, kEyelidLeft, kEyelidRight };

/// The group of the part named `part_name` (by the prefixes above).
LionHeadPart lionHeadPart(const std::string& part_name);

/// A turn about the line through `pivot` along +x (the head's frame).
struct LionHeadHinge {
  glm::dvec3 pivot{0.0};
  double degrees = 0.0;
};

/// The hinge of `part` for the motion's `jaw` and `eyelids` (each clamped to
/// 0..1); a still part turns by 0 degrees about the origin.
LionHeadHinge lionHeadHinge(LionHeadPart part, double jaw, double eyelids);

/// The transform of `part` in the head's frame for `jaw` and `eyelids`:
/// translate(pivot) · rotate(degrees about +x) · translate(-pivot). The
/// renderer draws the part with the head's transform times this; the export
/// writes it as a pivot node (translation = pivot, rotation channel) over the
/// part's vertices moved by -pivot.
glm::dmat4 lionHeadPartTransform(LionHeadPart part, double jaw, double eyelids);

/// The dancers' limbs: the unit cylinder of bone.glb (radius 1, z from 0 to
/// 1) between a bone's joints, with this radius (m): the torso (pelvis to
/// chest) thicker than the arms, legs and neck.
constexpr double kDancerTorsoRadius = 0.11;
constexpr double kDancerLimbRadius = 0.05;
double dancerBoneRadius(const Bone& bone);

/// The tints that multiply bone.glb's base colours (linear RGB): the head
/// dancer, then the tail dancer.
inline const glm::vec4 kHeadDancerTint{0.75f, 0.12f, 0.08f, 1.0f};
inline const glm::vec4 kTailDancerTint{0.85f, 0.62f, 0.12f, 1.0f};

}  // namespace liondance
