#include "liondance/animator/motion.h"

namespace liondance {

const std::array<const char*, kJointCount> kJointNames = {
    "pelvis", "spine",      "chest",   "neck",    "head",  "l_shoulder", "l_elbow",
    "l_hand", "r_shoulder", "r_elbow", "r_hand",  "l_hip", "l_knee",     "l_ankle",
    "l_toe",  "r_hip",      "r_knee",  "r_ankle", "r_toe"};

const std::array<Bone, kJointCount - 1> kBones = {{
    {kPelvis, kSpine},
    {kSpine, kChest},
    {kChest, kNeck},
    {kNeck, kHeadJoint},
    {kChest, kLeftShoulder},
    {kLeftShoulder, kLeftElbow},
    {kLeftElbow, kLeftHand},
    {kChest, kRightShoulder},
    {kRightShoulder, kRightElbow},
    {kRightElbow, kRightHand},
    {kPelvis, kLeftHip},
    {kLeftHip, kLeftKnee},
    {kLeftKnee, kLeftAnkle},
    {kLeftAnkle, kLeftToe},
    {kPelvis, kRightHip},
    {kRightHip, kRightKnee},
    {kRightKnee, kRightAnkle},
    {kRightAnkle, kRightToe},
}};

}  // namespace liondance
