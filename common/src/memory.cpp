#include "vgpu/memory.h"

#include <atomic>
#include <cstdlib>
#include <mutex>

namespace vgpu {

namespace {

std::atomic<uint64_t> g_reserved{0};
std::atomic<uint64_t> g_limit{0};  // 0: not read yet
std::once_flag g_once;
std::string g_envError;

void readEnvironment() {
  std::call_once(g_once, [] {
    uint64_t limit = kDefaultMemoryLimit;
    if (const char* env = std::getenv("VGPU_MAX_MEMORY")) {
      uint64_t v = 0;
      if (parseMemorySize(env, &v) && v > 0) limit = v;
      else g_envError = std::string("VGPU_MAX_MEMORY='") + env + "' is not a size (bytes, or a number with K, M or G)";
    }
    uint64_t unset = 0;
    g_limit.compare_exchange_strong(unset, limit);
  });
}

uint64_t mib(uint64_t bytes) { return (bytes + (1u << 20) - 1) >> 20; }

}  // namespace

bool parseMemorySize(std::string_view text, uint64_t* bytes) {
  if (text.empty()) return false;
  uint64_t v = 0;
  size_t i = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    if (v > (~uint64_t(0) - 9) / 10) return false;
    v = v * 10 + uint64_t(text[i] - '0');
  }
  if (i == 0) return false;
  int shift = 0;
  if (i < text.size()) {
    switch (text[i]) {
      case 'k': case 'K': shift = 10; break;
      case 'm': case 'M': shift = 20; break;
      case 'g': case 'G': shift = 30; break;
      default: return false;
    }
    ++i;
    if (i < text.size() && (text[i] == 'i' || text[i] == 'I')) ++i;  // "MiB" spellings
    if (i < text.size() && (text[i] == 'b' || text[i] == 'B')) ++i;
    if (i != text.size()) return false;
  }
  if (shift && v > (~uint64_t(0) >> shift)) return false;
  *bytes = v << shift;
  return true;
}

uint64_t memoryLimit() {
  readEnvironment();
  return g_limit.load();
}

void setMemoryLimit(uint64_t bytes) {
  readEnvironment();
  g_limit.store(bytes);
}

std::string memoryLimitError() {
  readEnvironment();
  return g_envError;
}

uint64_t memoryReserved() { return g_reserved.load(); }

std::string memoryLimitMessage(const std::string& what, uint64_t bytes) {
  const uint64_t limit = memoryLimit(), used = memoryReserved();
  const uint64_t left = used < limit ? limit - used : 0;
  return what + " needs " + std::to_string(mib(bytes)) + " MiB, more than the " + std::to_string(left >> 20) +
         " MiB left of vgpu's memory limit of " + std::to_string(limit >> 20) + " MiB (VGPU_MAX_MEMORY)";
}

MemoryReservation::~MemoryReservation() {
  if (bytes_) g_reserved.fetch_sub(bytes_);
}

MemoryReservation& MemoryReservation::operator=(MemoryReservation&& o) noexcept {
  if (this != &o) {
    if (bytes_) g_reserved.fetch_sub(bytes_);
    bytes_ = o.bytes_;
    o.bytes_ = 0;
  }
  return *this;
}

bool MemoryReservation::resize(uint64_t bytes) {
  if (bytes <= bytes_) {
    g_reserved.fetch_sub(bytes_ - bytes);
    bytes_ = bytes;
    return true;
  }
  const uint64_t grow = bytes - bytes_, limit = memoryLimit();
  uint64_t cur = g_reserved.load();
  do {
    if (cur > limit || grow > limit - cur) return false;
  } while (!g_reserved.compare_exchange_weak(cur, cur + grow));
  bytes_ = bytes;
  return true;
}

}  // namespace vgpu
