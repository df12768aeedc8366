#!/usr/bin/env python3
"""Writes a routine's motion by hand (liondance-motion/1.3): a tempo, events
on beats (a greeting's bows, walks, a jump, the green: bite, pull, chew,
spit, a last bow), and contacts that leave the poles for the jump. The poses
stand still (the drums read only the timing and the contacts).

    make_routine_motion.py OUT.json [--tempo BPM]

Beats (from 0 at time 0): hold 0; bow 1, 2, 3; walk phases 4..7; the jump's
event 8, its takeoff 10 and landing 12 (as the animator writes them), both
dancers in the air from the frame nearest beat 10 (the tail one frame later)
to the frame nearest beat 12; walk 12, 13; green 14; bite
16; pull 17; chew 18, 19; spit 20; bow 22; hold 24; the clip ends at beat 26."""
import argparse
import json

JOINTS = ['pelvis', 'spine', 'chest', 'neck', 'head', 'l_shoulder', 'l_elbow', 'l_hand', 'r_shoulder', 'r_elbow',
          'r_hand', 'l_hip', 'l_knee', 'l_ankle', 'l_toe', 'r_hip', 'r_knee', 'r_ankle', 'r_toe']
BONES = [['pelvis', 'spine'], ['spine', 'chest'], ['chest', 'neck'], ['neck', 'head'], ['chest', 'l_shoulder'],
         ['l_shoulder', 'l_elbow'], ['l_elbow', 'l_hand'], ['chest', 'r_shoulder'], ['r_shoulder', 'r_elbow'],
         ['r_elbow', 'r_hand'], ['pelvis', 'l_hip'], ['l_hip', 'l_knee'], ['l_knee', 'l_ankle'],
         ['l_ankle', 'l_toe'], ['pelvis', 'r_hip'], ['r_hip', 'r_knee'], ['r_knee', 'r_ankle'],
         ['r_ankle', 'r_toe']]
FPS = 30.0

# (beat, type, phase, name)
EVENTS = [(0, 'hold', 0, ''), (1, 'gesture', 0, 'bow'), (2, 'gesture', 0, 'bow'), (3, 'gesture', 0, 'bow'),
          (4, 'walk', 1, ''), (5, 'walk', 2, ''), (6, 'walk', 1, ''), (7, 'walk', 2, ''), (8, 'jump', 0, ''),
          (10, 'takeoff', 0, ''), (12, 'landing', 0, ''), (12, 'walk', 1, ''), (13, 'walk', 2, ''), (14, 'green', 0, ''), (16, 'bite', 0, ''),
          (17, 'pull', 0, ''), (18, 'chew', 0, ''), (19, 'chew', 0, ''), (20, 'spit', 0, ''),
          (22, 'gesture', 0, 'bow'), (24, 'hold', 0, '')]
TAKE_OFF, LANDING, END = 10, 12, 26


def dancer(x, contact):
    joints = [[x, 0.1 * j, 0.05 * j] for j in range(len(JOINTS))]
    return {'joints': joints, 'contact': {'left': contact[0], 'right': contact[1]}}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('out')
    parser.add_argument('--tempo', type=float, default=96.0)
    args = parser.parse_args()
    beat = 60.0 / args.tempo

    def nearest(b):
        return int(round(b * beat * FPS))

    count = nearest(END)
    frames = []
    for i in range(count):
        head_up = nearest(TAKE_OFF) <= i < nearest(LANDING)
        tail_up = nearest(TAKE_OFF) + 1 <= i < nearest(LANDING)
        frames.append({
            'time': round(i / FPS, 9),
            'head': dancer(0.0, (None, None) if head_up else (0, 1)),
            'tail': dancer(-1.0, (None, None) if tail_up else (2, 3)),
            'lion_head': {'position': [0.3, 0.0, 1.5], 'rotation': [0, 0, 0, 1], 'jaw': 0, 'eyelids': 0},
            'body': [[0.0, 0.0, 1.4], [-0.5, 0.0, 1.3], [-1.2, 0.0, 1.0]],
        })
    events = []
    for b, kind, phase, name in EVENTS:
        event = {'frame': nearest(b), 'move': -1 if kind in ('hold', 'gesture') else 0, 'type': kind,
                 'phase': phase, 'beat': b}
        if name:
            event['name'] = name
        events.append(event)
    motion = {
        'format': 'liondance-motion/1.3',
        'scene': 'routine_by_hand',
        'program': 'make_routine_motion.py',
        'overrides': [],
        'fps': FPS,
        'tempo_bpm': args.tempo,
        'frame_count': count,
        'duration': round((count - 1) / FPS, 9),
        'joints': JOINTS,
        'bones': BONES,
        'events': events,
        'frames': frames,
    }
    with open(args.out, 'w') as f:
        json.dump(motion, f, indent=1)
        f.write('\n')


if __name__ == '__main__':
    main()
