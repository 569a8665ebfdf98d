// vgpu's memory limit (vgpu/memory.h) on the device: sizes a user picks past it are refused with
// GL_OUT_OF_MEMORY and a message, nothing is allocated, and what objects hold is given back when
// they go. Sizes are hand-computed: RGBA8 colour and packed depth/stencil are 8 bytes a pixel,
// texels are held as RGBA floats (16 bytes).
#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <gtest/gtest.h>
#include <vgpu/device.h>
#include <vgpu/memory.h>

#include <climits>
#include <vector>

namespace {

constexpr uint64_t kMiB = 1 << 20;

// Runs a test under a given limit and restores the previous one.
class LimitScope {
 public:
  explicit LimitScope(uint64_t bytes) : saved_(vgpu::memoryLimit()) { vgpu::setMemoryLimit(bytes); }
  ~LimitScope() { vgpu::setMemoryLimit(saved_); }

 private:
  uint64_t saved_;
};

std::unique_ptr<vgpu::GLApi> context() {
  vgpu::ContextOptions o;
  o.threads = 1;
  return vgpu::createContext(o);
}

bool anyMessageHas(vgpu::GLApi& gl, const std::string& text) {
  bool found = false;
  for (const std::string& m : gl.takeDeviceMessages()) found |= m.find(text) != std::string::npos;
  return found;
}

}  // namespace

TEST(MemoryLimit, ParsesSizes) {
  uint64_t v = 0;
  EXPECT_TRUE(vgpu::parseMemorySize("4096", &v));
  EXPECT_EQ(v, 4096u);
  EXPECT_TRUE(vgpu::parseMemorySize("512M", &v));
  EXPECT_EQ(v, 512u * 1024 * 1024);
  EXPECT_TRUE(vgpu::parseMemorySize("4G", &v));
  EXPECT_EQ(v, 4ull * 1024 * 1024 * 1024);
  EXPECT_TRUE(vgpu::parseMemorySize("64KiB", &v));
  EXPECT_EQ(v, 65536u);
  for (const char* bad : {"", "G", "-1", "12X", "4GB7", "99999999999999999999", "17179869184G"})
    EXPECT_FALSE(vgpu::parseMemorySize(bad, &v)) << bad;
}

TEST(MemoryLimit, ReservationsAddUpAndGiveBack) {
  LimitScope limit(vgpu::memoryReserved() + 100 * kMiB);
  const uint64_t base = vgpu::memoryReserved();
  {
    vgpu::MemoryReservation a, b;
    EXPECT_TRUE(a.resize(60 * kMiB));
    EXPECT_FALSE(b.resize(41 * kMiB));  // 101 MiB together
    EXPECT_EQ(b.bytes(), 0u);
    EXPECT_TRUE(b.resize(40 * kMiB));
    EXPECT_EQ(vgpu::memoryReserved(), base + 100 * kMiB);
    EXPECT_TRUE(a.resize(10 * kMiB));  // shrinking always works
    EXPECT_EQ(vgpu::memoryReserved(), base + 50 * kMiB);
  }
  EXPECT_EQ(vgpu::memoryReserved(), base);
}

TEST(MemoryLimit, FramebufferPastTheLimitKeepsTheOldOne) {
  LimitScope limit(64 * kMiB);
  auto gl = context();
  gl->createFramebuffer(4096, 4096);  // 128 MiB
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_TRUE(anyMessageHas(*gl, "a 4096x4096 framebuffer needs 128 MiB"));
  gl->createFramebuffer(2048, 2048);  // 32 MiB: fits
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  gl->createFramebuffer(0, 16);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  gl->createFramebuffer(100000, 100000);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  gl->ClearColor(1, 0, 0, 1);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  uint8_t px[4] = {0, 0, 0, 0};
  gl->ReadPixels(2047, 2047, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(px[0], 255);
}

TEST(MemoryLimit, TexImageSizesThatOverflow32Bits) {
  auto gl = context();  // the default 4 GiB
  gl->BindTexture(GL_TEXTURE_2D, gl->GenTexture());
  // 16384 x 16384 RGBA floats are 2^32 bytes: past 4 GiB with the framebuffer held.
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_TRUE(anyMessageHas(*gl, "a 16384x16384x1 texture image needs 4096 MiB"));
  // Past GL_MAX_TEXTURE_SIZE (65536^2 texels are 2^32): refused as a bad value.
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 65536, 65536, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, INT_MAX, INT_MAX, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, -1, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  // A 3D texture of 2^31 texels (2048 x 1024 x 1024): 32 GiB.
  gl->BindTexture(GL_TEXTURE_3D, gl->GenTexture());
  gl->TexImage(GL_TEXTURE_3D, 0, GL_RGBA8, 2048, 1024, 1024, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_TRUE(anyMessageHas(*gl, "needs 32768 MiB"));
}

TEST(MemoryLimit, TexturesAndBuffersHoldTheirSizeUntilDeleted) {
  LimitScope limit(vgpu::memoryReserved() + 64 * kMiB);
  auto gl = context();
  const uint64_t withContext = vgpu::memoryReserved();
  EXPECT_EQ(withContext + 64 * kMiB - vgpu::memoryLimit(), 250u * 250 * 8);  // the 250x250 window
  GLuint tex = gl->GenTexture();
  gl->BindTexture(GL_TEXTURE_2D, tex);
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 1024, 1024, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // 16 MiB
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(vgpu::memoryReserved(), withContext + 16 * kMiB);
  GLuint buf = gl->GenBuffer();
  gl->BindBuffer(GL_ARRAY_BUFFER, buf);
  gl->BufferData(GL_ARRAY_BUFFER, GLsizeiptr(40 * kMiB), nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  gl->BufferData(GL_ARRAY_BUFFER, GLsizeiptr(1) << 40, nullptr, GL_STATIC_DRAW);  // 1 TiB
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_TRUE(anyMessageHas(*gl, "a buffer of 1099511627776 bytes needs 1048576 MiB"));
  // 16 + 40 MiB held: a second 16 MiB texture does not fit in 64 MiB.
  gl->BindTexture(GL_TEXTURE_2D, gl->GenTexture());
  gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 1024, 1024, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  gl->DeleteTexture(tex);
  gl->DeleteBuffer(buf);
  EXPECT_EQ(vgpu::memoryReserved(), withContext);
  gl.reset();
  EXPECT_EQ(vgpu::memoryReserved(), withContext - 250u * 250 * 8);
}

TEST(MemoryLimit, DrawArraysWithAHugeCount) {
  auto gl = context();
  gl->DrawArrays(GL_POINTS, 0, INT_MAX);
  EXPECT_EQ(gl->GetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_TRUE(anyMessageHas(*gl, "a draw of 2147483647 vertices needs"));
  gl->DrawElements(GL_POINTS, INT_MAX, GL_UNSIGNED_INT, nullptr);  // no element buffer, no pointer
  GLenum e = gl->GetError();
  EXPECT_TRUE(e == GL_OUT_OF_MEMORY || e == GL_INVALID_VALUE) << e;
}
