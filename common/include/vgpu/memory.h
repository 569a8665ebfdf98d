// vgpu's memory limit. The allocations whose size a user chooses (framebuffers, textures,
// buffers, a draw's vertex records and shader storage) are counted against one limit for the
// whole process: VGPU_MAX_MEMORY bytes (a whole number, or with a K, M or G suffix for powers of
// 1024), 4 GiB when unset. A request past it is refused; the GL device records
// GL_OUT_OF_MEMORY and says what needed how much (memoryLimitMessage).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace vgpu {

inline constexpr uint64_t kDefaultMemoryLimit = uint64_t(4) << 30;

// "4096", "512M", "4G" -> bytes. False for anything else (empty, negative, junk, overflow).
bool parseMemorySize(std::string_view text, uint64_t* bytes);

// The limit in force: VGPU_MAX_MEMORY as read at the first call (kDefaultMemoryLimit when unset
// or unreadable: memoryLimitError() tells which), or what setMemoryLimit() set last.
uint64_t memoryLimit();
void setMemoryLimit(uint64_t bytes);
// Empty when VGPU_MAX_MEMORY is unset or valid, else a message naming the bad value.
std::string memoryLimitError();
// Bytes held by every reservation of the process.
uint64_t memoryReserved();

// "WHAT needs N MiB, more than the N MiB left of vgpu's memory limit of N MiB (VGPU_MAX_MEMORY)".
std::string memoryLimitMessage(const std::string& what, uint64_t bytes);

// A share of the limit, held until it is resized or destroyed. Move-only; thread-safe.
class MemoryReservation {
 public:
  MemoryReservation() = default;
  ~MemoryReservation();
  MemoryReservation(MemoryReservation&& o) noexcept : bytes_(o.bytes_) { o.bytes_ = 0; }
  MemoryReservation& operator=(MemoryReservation&& o) noexcept;
  MemoryReservation(const MemoryReservation&) = delete;
  MemoryReservation& operator=(const MemoryReservation&) = delete;

  // Holds `bytes` instead of bytes(); false, holding what it held, when the process's
  // reservations would pass the limit. Shrinking always succeeds.
  bool resize(uint64_t bytes);
  uint64_t bytes() const { return bytes_; }

 private:
  uint64_t bytes_ = 0;
};

}  // namespace vgpu
