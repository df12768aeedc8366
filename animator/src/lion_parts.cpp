#include "liondance/animator/lion_parts.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace liondance {

namespace {

bool startsWith(const std::string& name, const char* prefix) { return name.rfind(prefix, 0) == 0; }

}  // namespace

LionHeadPart lionHeadPart(const std::string& part_name) {
  if (startsWith(part_name, kLionJawPart)) return LionHeadPart::kJaw;
  if (startsWith(part_name, kLionEyelidLeftPart)) return LionHeadPart::kEyelidLeft;
  if (startsWith(part_name, kLionEyelidRightPart)) return LionHeadPart::kEyelidRight;
  return LionHeadPart::kStill;
}

LionHeadHinge lionHeadHinge(LionHeadPart part, double jaw, double eyelids) {
  jaw = std::clamp(jaw, 0.0, 1.0);
  eyelids = std::clamp(eyelids, 0.0, 1.0);
  switch (part) {
    case LionHeadPart::kJaw:
      return {glm::dvec3(kLionJawHinge), -jaw * kLionJawOpenDeg};
    case LionHeadPart::kEyelidLeft:
      return {glm::dvec3(kLionEyeLeft), -eyelids * kLionEyelidShutDeg};
    case LionHeadPart::kEyelidRight:
      return {glm::dvec3(kLionEyeRight), -eyelids * kLionEyelidShutDeg};
    case LionHeadPart::kStill:
      break;
  }
  return {};
}

glm::dmat4 lionHeadPartTransform(LionHeadPart part, double jaw, double eyelids) {
  const LionHeadHinge h = lionHeadHinge(part, jaw, eyelids);
  return glm::translate(glm::dmat4(1.0), h.pivot) *
         glm::rotate(glm::dmat4(1.0), glm::radians(h.degrees), {1.0, 0.0, 0.0}) *
         glm::translate(glm::dmat4(1.0), -h.pivot);
}

double dancerBoneRadius(const Bone& bone) {
  const bool torso =
      (bone.parent == kPelvis && bone.child == kSpine) || (bone.parent == kSpine && bone.child == kChest);
  return torso ? kDancerTorsoRadius : kDancerLimbRadius;
}

}  // namespace liondance
