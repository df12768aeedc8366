#pragma once
// The lion's expression: its jaw and its eyelids, a function of the timeline
// and the time only, so any frame can be sampled alone (expression.cpp).

#include "liondance/animator/motion.h"
#include "timeline.h"

namespace liondance {

/// The lion's expression at time `t` (s): the jaw breathes half-open, gathers
/// shut in a jump's crouch, gapes in flight and snaps shut on the landing,
/// snaps open into a turn; the eyelids blink every
/// AnimationSettings::blink_interval s (±35 %, a seeded pattern), squeeze
/// shut on a landing and stay open through a turn. A function of the
/// timeline and `t` only.
LionExpression expressionAt(const Timeline& timeline, double t);

}  // namespace liondance
