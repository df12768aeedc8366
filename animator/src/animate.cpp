// From a plan to timed poses (SPEC §7–8), in three stages whose results a
// test can inspect: the rig (rig.h: the bodies, fitted to the plan), the
// timeline (timeline.h: holds, walk phases and jumps, each saying where every
// foot, pelvis and facing is at any time), and the poser (poser.h: frame i's
// skeletons, lion's head and cloth body).

#include <string>

#include "liondance/animator/animator.h"
#include "poser.h"
#include "rig.h"
#include "timeline.h"

namespace liondance {

Motion animate(const Scene& scene, const Plan& plan, const AnimationSettings& settings) {
  // The timeline needs only the rig's hips and feet, which the plan does not
  // change; the legs and tail arms are then fitted to it.
  Rig rig = unfittedRig(scene, settings);
  const Timeline timeline = buildTimeline(rig, scene, plan, settings);
  fitRig(rig, timeline, settings);

  Motion motion;
  motion.scene = scene.name;
  motion.overrides = scene.overrides;
  motion.fps = settings.fps;
  if (timeline.beat > 0.0) {
    // A routine: every event on its beat, at the frame nearest the beat's time.
    motion.tempo_bpm = timeline.tempo_bpm;
    for (const TimelineEvent& e : timeline.events)
      motion.events.push_back({nearestFrame(timeline, e.time), e.move, e.type, e.phase, e.beat, e.name});
    if (timeline.green) motion.green_rod = timeline.green->rod;
  } else {
    int last_move = -1;
    for (const Segment& seg : timeline.segments) {
      if (seg.turn && seg.move != last_move)
        motion.events.push_back({seg.first_frame, seg.move, "turn", 0, -1, ""});
      last_move = seg.move;
      motion.events.push_back({seg.first_frame, seg.move, eventType(seg), seg.phase, -1, ""});
    }
  }
  motion.frames.reserve(static_cast<std::size_t>(timeline.frame_count));
  for (int i = 0; i < timeline.frame_count; ++i) motion.frames.push_back(sampleFrame(rig, timeline, i));
  return motion;
}

}  // namespace liondance
