#pragma once
// The fixed measures of the dancers' postures, the lion's head and its cloth
// body: every constant the poser uses, in one place. Lengths are metres for a
// leg length R of kReferenceLegLength and scale with R (scaled()); angles are
// degrees; ratios have no unit. Directions are in the frame of what they are
// attached to (x right, y forward, z up).

#include <initializer_list>

namespace liondance {

/// m: the leg length R for which every default length of the skeleton, the
/// lion's head and the cloth is given; a scene's bodies scale by R / this.
constexpr double kReferenceLegLength = 0.95;

/// How the dancers hold their bodies: leans, bends and grips (no lengths, so
/// nothing to scale).
struct BodyDimensions {
  // Where the tail dancer's hands hold the head dancer's waist, how long the
  // arms are and how far the tail dancer may lean to reach are the scene's
  // (DancerLimits: waist_grip_*, arm_length, tail_max_lean_deg), shared with
  // the planner's rule 5.

  // The head dancer, holding the lion's head up in front.
  double head_lean_deg = 8.0;          ///< degrees forward of vertical, standing
  double head_crouch_lean_deg = 14.0;  ///< degrees more at the deepest crouch
  double head_neck_pitch = 0.5;        ///< fraction of the torso's lean the neck and head take
  double head_torso_turn = 0.5;        ///< fraction of the way to the lion's facing the upper body turns
  double head_elbow_outward = 1.0;     ///< sideways part of the elbows' bend (down is 1)

  // The tail dancer, bent forward to the head dancer's waist.
  double tail_lean_deg = 35.0;         ///< degrees forward of vertical, natural
  double tail_crouch_lean_deg = 10.0;  ///< degrees more at the deepest crouch
  double tail_neck_pitch = 0.85;       ///< fraction of the torso's lean the neck and head take
  double tail_elbow_outward = 0.6;     ///< sideways part of the elbows' bend (down is 1)
  /// Of an arm's full length (shoulder to palm), what a hand reaches without
  /// locking the elbow: the tail dancer leans no more than it needs to bring
  /// both grips within it (and as close as it can when none does).
  double comfortable_reach = 0.97;

  // Both dancers.
  double knee_outward = 0.15;  ///< sideways part of the knees' bend (forward along the hips' facing is 1)
};

/// Where the head dancer holds the lion's head (m, for R = kReferenceLegLength).
struct LionHeadDimensions {
  double ahead_of_chest =
      0.30;  ///< m the head's centre is in front of the head dancer's chest, along the torso's facing
  double above_chest = 0.44;      ///< m the head's centre is above the chest (before the step bob)
  double grip_half_width = 0.17;  ///< m from the head's centre to each hand, sideways, in the head's frame
  double grip_behind = 0.10;      ///< m the hands are behind the head's centre, in the head's frame
  double grip_below = 0.12;       ///< m the hands are below the head's centre, in the head's frame

  /// Every length multiplied by `k` (R / kReferenceLegLength).
  LionHeadDimensions scaled(double k) const {
    LionHeadDimensions d = *this;
    for (double* v : {&d.ahead_of_chest, &d.above_chest, &d.grip_half_width, &d.grip_behind, &d.grip_below})
      *v *= k;
    return d;
  }
};

/// The anchors the cloth body is hung from, from the back of the lion's head
/// to the tail (m, for R = kReferenceLegLength).
struct ClothDimensions {
  double head_back_behind = 0.15;   ///< m the first anchor is behind the lion head's centre, in its frame
  double head_back_above = 0.05;    ///< m the first anchor is above the lion head's centre, in its frame
  double above_head_chest = 0.30;   ///< m above the head dancer's chest joint (over his back)
  double behind_head_chest = 0.25;  ///< m behind it, along the lion head's facing (at most half-way)
  double above_tail_head = 0.25;    ///< m above the tail dancer's head joint
  /// The steepest the cloth climbs or drops from over the head dancer's back
  /// to over the tail dancer's head (rise over run; a ratio, not scaled).
  double max_slope = 1.0;
  double above_tail_chest =
      0.24;  ///< m out of the tail dancer's back from his chest joint, square to his spine
  double above_tail_pelvis = 0.22;  ///< m out of his back from his pelvis (over the hips)
  double tail_behind = 0.45;  ///< m the tail is behind the tail dancer's pelvis, along its torso's facing
  double tail_above = 0.02;   ///< m the tail is above the tail dancer's pelvis

  /// Every length multiplied by `k` (R / kReferenceLegLength).
  ClothDimensions scaled(double k) const {
    ClothDimensions d = *this;
    for (double* v :
         {&d.head_back_behind, &d.head_back_above, &d.above_head_chest, &d.behind_head_chest,
          &d.above_tail_head, &d.above_tail_chest, &d.above_tail_pelvis, &d.tail_behind, &d.tail_above})
      *v *= k;
    return d;
  }
};

}  // namespace liondance
