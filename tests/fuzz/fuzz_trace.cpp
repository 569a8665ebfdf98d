// libFuzzer target: the apitrace reader (trace/) on a whole file in memory, call by call to the
// end or the first error. A refusal must say why.
#include <vgpu/trace.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  vgpu::trace::Reader reader;
  if (!reader.openBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.trace")) {
    if (reader.error().empty()) __builtin_trap();
    return 0;
  }
  vgpu::trace::Call call;
  for (int n = 0; n < 1000000 && reader.next(call); ++n) {
    for (size_t i = 0; i < call.args.size(); ++i) (void)call.arg(i).toDouble();
  }
  return 0;
}
