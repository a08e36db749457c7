#pragma once
// Clip timing: which frames a clip has and at what time each one is.
//
// Frame f is at t = start + f / fps, computed from the integer f (never by accumulating a time
// step, so frame 10000 is as exact as frame 1 and any frame can be rendered alone).
//
// Frame count, with x = duration * fps (the duration in frames) and a tolerance
// eps = 1e-9 * max(1, x) for the rounding of x itself:
//   not looping: the frames whose time lies in [start, start + duration]: floor(x + eps) + 1,
//                both ends included (duration 2 s at 30 fps: frames 0..60, 61 frames);
//   looping:     the frames whose time lies in [start, start + duration): ceil(x - eps), at least
//                1, so the last frame is not a copy of the first one that follows it (2 s at
//                30 fps: frames 0..59). For a whole number of frames this is round(x); for a
//                fractional x it keeps every frame before the loop point (10.4 frames: 11).
// Looping only decides the frame count; what the channels do after their last key is their own
// extrapolation.
namespace articula::animation {

struct Timing {
  double fps = 30.0;      // frames per second, > 0
  double duration = 0.0;  // seconds, >= 0
  double start = 0.0;     // seconds: the time of frame 0
  bool loop = false;
};

// Throws std::invalid_argument unless fps is finite and > 0, duration finite and >= 0, start
// finite, and the count fits an int.
int frameCount(const Timing& timing);

// start + frame / fps (seconds). Any integer frame, also outside [0, frameCount).
double frameTime(const Timing& timing, int frame);

}  // namespace articula::animation
