// The motion's vocabulary (motion.h): the 19 joints named as the file format
// (animator/README.md) lists them, the bones a tree rooted at the pelvis, and
// the version constants the reader and writer use.

#include "liondance/animator/motion.h"

#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>

namespace liondance {
namespace {

TEST(Motion, JointsAreNamedAsTheFileFormatLists) {
  const std::array<std::string, 19> expected = {"pelvis",     "spine",   "chest",   "neck",       "head",
                                                "l_shoulder", "l_elbow", "l_hand",  "r_shoulder", "r_elbow",
                                                "r_hand",     "l_hip",   "l_knee",  "l_ankle",    "l_toe",
                                                "r_hip",      "r_knee",  "r_ankle", "r_toe"};
  ASSERT_EQ(static_cast<int>(kJointCount), 19);
  for (int j = 0; j < kJointCount; ++j)
    EXPECT_EQ(kJointNames[static_cast<std::size_t>(j)], expected[static_cast<std::size_t>(j)]) << j;
  EXPECT_STREQ(kJointNames[kHeadJoint], "head");
  EXPECT_STREQ(kJointNames[kLeftAnkle], "l_ankle");
  EXPECT_STREQ(kJointNames[kRightToe], "r_toe");
}

TEST(Motion, BonesAreATreeRootedAtThePelvis) {
  std::array<int, kJointCount> parents{};
  parents.fill(-1);
  for (const Bone& b : kBones) {
    EXPECT_NE(b.child, kPelvis) << "the pelvis is the root";
    EXPECT_EQ(parents[b.child], -1) << kJointNames[b.child] << " has two parents";
    parents[b.child] = b.parent;
  }
  // Every joint but the pelvis has a parent, and following parents reaches
  // the pelvis without a cycle.
  for (int j = 0; j < kJointCount; ++j) {
    if (j == kPelvis) continue;
    EXPECT_NE(parents[static_cast<std::size_t>(j)], -1) << kJointNames[j];
    int at = j, steps = 0;
    while (at != kPelvis && at != -1 && steps <= kJointCount)
      at = parents[static_cast<std::size_t>(at)], ++steps;
    EXPECT_EQ(at, kPelvis) << kJointNames[j];
  }
  // A parent is listed before its children's bones: the file's bones can be walked in order.
  std::set<int> reached{kPelvis};
  for (const Bone& b : kBones) {
    EXPECT_TRUE(reached.count(b.parent)) << kJointNames[b.parent] << " -> " << kJointNames[b.child];
    reached.insert(b.child);
  }
}

TEST(Motion, LimbsAreChainsOnTheirOwnSide) {
  auto parentOf = [](Joint child) {
    for (const Bone& b : kBones)
      if (b.child == child) return b.parent;
    return kJointCount;
  };
  EXPECT_EQ(parentOf(kLeftToe), kLeftAnkle);
  EXPECT_EQ(parentOf(kLeftAnkle), kLeftKnee);
  EXPECT_EQ(parentOf(kLeftKnee), kLeftHip);
  EXPECT_EQ(parentOf(kLeftHip), kPelvis);
  EXPECT_EQ(parentOf(kRightHand), kRightElbow);
  EXPECT_EQ(parentOf(kRightElbow), kRightShoulder);
  EXPECT_EQ(parentOf(kRightShoulder), kChest);
  EXPECT_EQ(parentOf(kHeadJoint), kNeck);
  EXPECT_EQ(parentOf(kChest), kSpine);
}

TEST(Motion, FormatVersionsAndDefaults) {
  EXPECT_EQ(kMotionFormat12, (FormatVersion{1, 2}));  // jaw and eyelids
  EXPECT_EQ(kMotionFormat11, (FormatVersion{1, 1}));
  EXPECT_EQ(kMotionFormat10, (FormatVersion{1, 0}));
  const DancerPose pose;
  EXPECT_EQ(pose.contact_left, kNoPole);  // in the air until told otherwise
  EXPECT_EQ(pose.contact_right, kNoPole);
  const LionHeadPose head;
  EXPECT_EQ(head.rotation, glm::dquat(1.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(head.jaw, 0.0);
  EXPECT_EQ(head.eyelids, 0.0);
  EXPECT_EQ(Motion{}.fps, 30.0);
}

}  // namespace
}  // namespace liondance
