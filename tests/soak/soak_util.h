// What the soaks share (device_soak.cpp: vgpu's device; gl_soak.cpp: the GL library through its C
// API): the resident memory, the failure count, the program they draw with and the pixel a frame
// must read back, worked out by hand.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace soak {

inline long residentMiB() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * 4096 / (1 << 20);
}

inline const char* kVertex =
    "attribute vec2 pos;\n"
    "varying vec2 uv;\n"
    "void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }\n";
inline const char* kFragment =
    "uniform float level;\n"
    "uniform sampler2D tex;\n"
    "varying vec2 uv;\n"
    "void main() { gl_FragColor = vec4(level, texture2D(tex, uv).g, 0.25, 1.0); }\n";

inline std::atomic<int> failures{0};

inline void fail(int thread, int frame, const std::string& what) {
  if (failures.fetch_add(1) < 10) std::fprintf(stderr, "thread %d frame %d: %s\n", thread, frame, what.c_str());
}

// Frame f's 4x4 texture: green = f % 2.
inline std::vector<uint8_t> texels(int frame) {
  std::vector<uint8_t> t(4 * 4 * 4, 0);
  for (size_t i = 0; i < 16; ++i) t[i * 4 + 1] = frame % 2 ? 255 : 0;
  return t;
}

// By hand: red is frame % 256, green the texture's, blue 0.25 * 255 rounded, alpha 255.
inline void check(int thread, int frame, const uint8_t px[4]) {
  if (px[0] != frame % 256 || px[1] != (frame % 2 ? 255 : 0) || px[2] != 64 || px[3] != 255)
    fail(thread, frame, "pixel " + std::to_string(px[0]) + "," + std::to_string(px[1]) + "," + std::to_string(px[2]) +
                            "," + std::to_string(px[3]));
}

inline void report(int thread, int frame, int frames, int every) {
  if (thread == 0 && (frame % every == 0 || frame == frames - 1)) {
    std::printf("frame %d: resident %ld MiB\n", frame, residentMiB());
    std::fflush(stdout);
  }
}

// THREADS threads of soak(thread, frames, report); the exit status.
template <class Soak>
int run(int argc, char** argv, const char* name, Soak soak) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 8;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 10000;
  const int every = argc > 3 ? std::max(1, std::atoi(argv[3])) : 1000;
  if (threads < 1 || frames < 1) {
    std::fprintf(stderr, "usage: %s [THREADS] [FRAMES] [REPORT]\n", name);
    return 2;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(soak, t, frames, every);
  for (auto& th : pool) th.join();
  std::printf("%d threads x %d frames: %d failures; resident %ld MiB at the end\n", threads, frames, failures.load(),
              residentMiB());
  return failures.load() ? 1 : 0;
}

}  // namespace soak
