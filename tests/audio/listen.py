#!/usr/bin/env python3
"""The drums heard as a listener hears them: Debian's aubioonset finds the
onsets of the WAV, and they must fall on the motion's accented hits.

    listen.py DRUMS.wav MOTION.json [--min-share 0.9] [--tolerance 0.02]

The accented hits are computed here from the motion, by the rules of
audio/README.md, apart from the program's own code:
  - each event at its time (its beat's exact time, beat x 60 / tempo_bpm,
    in a motion with a tempo; else its frame's time), but "jump", whose
    event starts the roll;
  - the lion's take-offs and landings: each dancer's flight runs over the
    frames with neither foot on a pole, from half a frame before its first
    frame to half a frame before the first frame back on one; overlapping
    flights are one jump, which takes off with the first dancer to leave and
    lands with the first back (a landing the motion does not reach is none);
    in a motion with a tempo a time within one frame of a beat is that beat;
  - inside [0, frame_count / fps); hits closer than 60 ms merged into the first.

The onsets: `aubioonset -i DRUMS.wav -O energy -t 0.3 -M 0.05 -s -70`
(energy detection, aubio's default threshold, at most one
onset per 50 ms, nothing under -70 dB). An onset is strong when the drums'
loudness (the RMS of 5 ms windows, the largest in [t - 3 ms, t + 30 ms])
rises over what it was just before (the largest in [t - 60 ms, t - 10 ms])
by at least a third of the largest such rise in the file: the groove between
the accents is far quieter, and only strong onsets must be accents.

Passes when at least --min-share of the accented hits have an onset within
--tolerance seconds, and at least --min-share of the strong onsets have an
accented hit within --tolerance. Prints both shares and every miss.
Exit 0 pass, 1 fail, 77 aubioonset is not installed."""
import argparse
import array
import json
import math
import shutil
import subprocess
import sys
import wave

AUBIO_FLAGS = ['-O', 'energy', '-t', '0.3', '-M', '0.05', '-s', '-70']
MERGE = 0.06  # seconds
STRONG_SHARE = 1.0 / 3.0


def accents(motion):
    fps = motion['fps']
    frames = motion['frames']
    tempo = motion.get('tempo_bpm', 0) or 0
    beat = 60.0 / (tempo if tempo > 0 else 120.0)
    duration = len(frames) / fps
    half = 0.5 / fps

    def snapped(t):
        if tempo <= 0:
            return t
        nearest = round(t / beat) * beat
        return nearest if abs(nearest - t) <= 1.0 / fps else t

    def frame_time(i):
        return frames[i]['time'] if 0 <= i < len(frames) else i / fps

    hits = []
    for e in motion['events']:
        if e['type'] == 'jump':
            continue
        b = e.get('beat', -1)
        hits.append((b * beat if tempo > 0 and b >= 0 else frame_time(e['frame']), e['type']))
    flights = []  # (take-off, landing, lands)
    for dancer in ('head', 'tail'):
        start = None
        for i in range(len(frames) + 1):
            up = i < len(frames) and all(frames[i][dancer]['contact'][s] is None for s in ('left', 'right'))
            if up and start is None:
                start = frames[i]['time'] - half if i > 0 else frames[i]['time']
            if not up and start is not None:
                lands = i < len(frames)
                flights.append((start, frames[i]['time'] - half if lands else frames[-1]['time'] + half, lands))
                start = None
    jumps = []  # [take-off, first landing, lands, last landing]
    for take_off, landing, lands in sorted(flights, key=lambda f: f[0]):
        if jumps and take_off <= jumps[-1][3]:
            j = jumps[-1]
            if lands and (not j[2] or landing < j[1]):
                j[1] = landing
            j[2] = j[2] or lands
            j[3] = max(j[3], landing)
        else:
            jumps.append([take_off, landing, lands, landing])
    for take_off, landing, lands, _ in jumps:
        hits.append((snapped(take_off), 'take-off'))
        if lands:
            hits.append((snapped(landing), 'landing'))
    hits.sort(key=lambda h: h[0])
    merged = []
    for t, what in hits:
        if t < 0 or t >= duration:
            continue
        if merged and t - merged[-1][0] < MERGE:
            continue
        merged.append((t, what))
    return merged


def loudness(path):
    """RMS of 5 ms windows of the mono mix, and the window's length in seconds."""
    w = wave.open(path)
    rate, channels = w.getframerate(), w.getnchannels()
    assert w.getsampwidth() == 2, 'expected 16-bit PCM'
    raw = array.array('h', w.readframes(w.getnframes()))
    if sys.byteorder != 'little':
        raw.byteswap()
    win = int(0.005 * rate)
    step = win * channels
    scale = 1.0 / (32768.0 * channels)
    env = []
    for start in range(0, len(raw) - step + 1, step):
        block = raw[start:start + step]
        total = 0.0
        for f in range(0, step, channels):
            v = sum(block[f:f + channels]) * scale
            total += v * v
        env.append(math.sqrt(total / win))
    return env, win / rate


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('wav')
    parser.add_argument('motion')
    parser.add_argument('--min-share', type=float, default=0.9)
    parser.add_argument('--tolerance', type=float, default=0.02)
    parser.add_argument('--aubio-flags', default=' '.join(AUBIO_FLAGS), help='aubioonset\'s options')
    args = parser.parse_args()
    if not shutil.which('aubioonset'):
        print('aubioonset is not installed (apt-get install aubio-tools): skipped')
        return 77
    expected = accents(json.load(open(args.motion)))
    command = ['aubioonset', '-i', args.wav] + args.aubio_flags.split()
    onsets = [float(v) for v in subprocess.run(command, capture_output=True, text=True, check=True).stdout.split()]
    env, dt = loudness(args.wav)

    def level(a, b):
        lo, hi = max(0, int(a / dt)), min(len(env), int(b / dt) + 1)
        return max(env[lo:hi]) if hi > lo else 0.0

    rises = [level(t - 0.003, t + 0.03) - level(t - 0.06, t - 0.01) for t in onsets]
    floor = STRONG_SHARE * max(rises, default=0.0)
    strong = [t for t, r in zip(onsets, rises) if r >= floor]

    def near(t, others):
        return min((abs(t - o) for o in others), default=math.inf)

    found = [(t, what) for t, what in expected if near(t, onsets) <= args.tolerance]
    placed = [t for t in strong if near(t, [e for e, _ in expected]) <= args.tolerance]
    recall = len(found) / len(expected) if expected else 0.0
    precision = len(placed) / len(strong) if strong else 0.0
    print(f'{" ".join(command)}')
    print(f'{len(onsets)} onsets, {len(strong)} strong (rise >= {floor:.3f}); {len(expected)} accented hits')
    print(f'accented hits with an onset within {args.tolerance * 1000:.0f} ms: {len(found)}/{len(expected)} '
          f'= {100 * recall:.1f} %')
    print(f'strong onsets on an accented hit: {len(placed)}/{len(strong)} = {100 * precision:.1f} %')
    if found:
        errors = [1000 * near(t, onsets) for t, _ in found]
        print(f'onset to accented hit: mean {sum(errors) / len(errors):.1f} ms, worst {max(errors):.1f} ms')
    for t, what in expected:
        if (t, what) not in found:
            print(f'  no onset for the {what} at {t:.4f} s (nearest {1000 * near(t, onsets):.1f} ms away)')
    for t in strong:
        if t not in placed:
            print(f'  strong onset at {t:.4f} s on no accented hit '
                  f'(nearest {1000 * near(t, [e for e, _ in expected]):.1f} ms away)')
    if len(expected) < 3:
        print('too few accented hits to judge')
        return 1
    return 0 if recall >= args.min_share and precision >= args.min_share else 1


if __name__ == '__main__':
    sys.exit(main())
