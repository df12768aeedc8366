#pragma once
// The fixture several animator tests share: the lane scene of test_scenes.h,
// its hand-made plan, default animation settings, the rig fitted to that plan
// and its timeline.

#include <gtest/gtest.h>

#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance::test {

struct LaneTimeline : ::testing::Test {
  Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  AnimationSettings settings;
  Rig rig = buildRig(scene, plan, settings);
  Timeline timeline = buildTimeline(rig, scene, plan, settings);
};

}  // namespace liondance::test
