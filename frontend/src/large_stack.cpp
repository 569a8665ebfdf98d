// glslang recurses once per nested expression while parsing and once per block
// while ordering SPIR-V blocks (spv::Builder's ReadableOrderTraverser), so a long
// but valid shader (tens of thousands of sequential ifs) overflows a default
// 8 MiB stack. The glslang step therefore runs on a thread whose stack is
// reserved large; only the pages it touches are committed.
#include <pthread.h>

#include <functional>

#include "passes.h"

namespace vgpu::frontend {

namespace {

constexpr size_t kStackBytes = size_t(512) << 20;

void* trampoline(void* arg) {
  (*static_cast<const std::function<void()>*>(arg))();
  return nullptr;
}

}  // namespace

void runWithLargeStack(const std::function<void()>& work) {
  pthread_attr_t attr;
  pthread_t thread;
  bool started = pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, kStackBytes) == 0 &&
                 pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&work)) == 0;
  pthread_attr_destroy(&attr);
  if (started) pthread_join(thread, nullptr);
  else work();  // no thread could be made: run here, with the caller's stack
}

}  // namespace vgpu::frontend
