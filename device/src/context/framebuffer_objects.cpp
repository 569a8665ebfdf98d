// Framebuffer objects (GL_ARB_framebuffer_object, GL_EXT_framebuffer_object/_blit): renderbuffers,
// attachments of renderbuffers and texture images, completeness, separate draw and read
// bindings, glDrawBuffers, glBlitFramebuffer.
//
// raster draws into one raster::Framebuffer (colour attachments of one format and a D24S8
// depth/stencil buffer). A bound framebuffer object is drawn through such a "surface": built
// from the images of its attachments when first drawn to (surface colour i is the attachment
// of draw buffer i), and written back into those images, quantised to their formats, when it
// is released: when the binding, an attachment, a draw or read buffer, a renderbuffer's storage
// or a texture image changes, or the images are read through another framebuffer.
//
// Multisampled renderbuffers have raster::kMaxSamples samples (GL_MAX_SAMPLES; a request for 1
// to 4 gets 4, as on llvmpipe) held as one image plane per sample; the surface of a framebuffer of
// them is a multisampled raster::Framebuffer, and glBlitFramebuffer resolves it.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "context.h"
#include "pixel_pack.h"

namespace vgpu::ctx {

namespace {

bool isColorBase(GLenum base) {
  switch (base) {
    case GL_RGBA: case GL_RGB: case GL_RG: case GL_RED: case GL_ALPHA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
    case GL_INTENSITY:
      return true;
    default: return false;
  }
}

bool isFloatKind(const builtins::InternalFormat& f) {
  return f.kind == builtins::InternalFormat::Kind::Float || f.kind == builtins::InternalFormat::Kind::Half;
}

// Which of R, G, B, A (and luminance / intensity as red) a base format keeps.
std::array<bool, 4> channelsOf(GLenum base) {
  switch (base) {
    case GL_RGBA: return {true, true, true, true};
    case GL_RGB: return {true, true, true, false};
    case GL_RG: return {true, true, false, false};
    case GL_RED: case GL_LUMINANCE: case GL_INTENSITY: return {true, false, false, false};
    case GL_ALPHA: return {false, false, false, true};
    case GL_LUMINANCE_ALPHA: return {true, false, false, true};
    default: return {false, false, false, false};
  }
}

bool isStencilIndexFormat(GLenum f) {
  return f == GL_STENCIL_INDEX || f == GL_STENCIL_INDEX1 || f == GL_STENCIL_INDEX4 || f == GL_STENCIL_INDEX8 ||
         f == GL_STENCIL_INDEX16;
}

// An attachment's image as the surface reads and writes it.
struct Image {
  int width = 0, height = 0;
  builtins::InternalFormat format;
  bool depth = false, stencil = false;
  builtins::Texture* texture = nullptr;
  GLenum imageTarget = 0;
  int level = 0, layer = 0;
  const float* texels = nullptr;  // RGBA floats, rows bottom-up, `width` texels a row (sample 0)
  RenderbufferObject* renderbuffer = nullptr;
  int samples = 0;  // GL_RENDERBUFFER_SAMPLES; texels holds `samples` planes of width x height
};

int colorIndexOf(GLenum attachment) {
  const int i = int(attachment) - GL_COLOR_ATTACHMENT0;
  return i >= 0 && i < raster::kMaxColorAttachments ? i : -1;
}

bool isFramebufferTarget(GLenum target) {
  return target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER || target == GL_READ_FRAMEBUFFER;
}

}  // namespace

// --- names and bindings ----------------------------------------------------------------

namespace {

// n names not in `used` (which holds the generated ones and those bound without glGen*).
void generateNames(std::set<GLuint>& used, GLuint& next, GLsizei n, GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) {
    while (next == 0 || used.count(next)) ++next;
    used.insert(next);
    names[i] = next++;
  }
}

}  // namespace

void Context::GenFramebuffers(GLsizei n, GLuint* names) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  generateNames(framebufferNames_, nextFramebufferName_, n, names);
}

void Context::GenRenderbuffers(GLsizei n, GLuint* names) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  generateNames(renderbufferNames_, nextRenderbufferName_, n, names);
}

FramebufferObject* Context::framebufferObject(GLuint name) {
  auto it = framebuffers_.find(name);
  return it == framebuffers_.end() ? nullptr : &it->second;
}

void Context::BindFramebuffer(GLenum target, GLuint name) {
  VGPU_NOT_IN_BEGIN();
  if (!isFramebufferTarget(target)) return record(GL_INVALID_ENUM);
  if (name && !framebuffers_.count(name)) {
    framebufferNames_.insert(name);
    framebuffers_[name] = FramebufferObject{};
  }
  if (target != GL_READ_FRAMEBUFFER && drawFbo_ != name) {
    releaseSurface();
    drawFbo_ = name;
  }
  if (target != GL_DRAW_FRAMEBUFFER) readFbo_ = name;
  updateColorWrites();
}

void Context::DeleteFramebuffers(GLsizei n, const GLuint* names) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (!name) continue;
    if (name == drawFbo_) {
      releaseSurface();
      drawFbo_ = 0;
    }
    if (name == readFbo_) readFbo_ = 0;
    framebuffers_.erase(name);
    framebufferNames_.erase(name);
  }
  updateColorWrites();
  releaseHiddenObjects();
}

GLboolean Context::IsFramebuffer(GLuint name) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return name && framebuffers_.count(name) ? GL_TRUE : GL_FALSE;
}

void Context::BindRenderbuffer(GLenum target, GLuint name) {
  VGPU_NOT_IN_BEGIN();
  if (target != GL_RENDERBUFFER) return record(GL_INVALID_ENUM);
  if (name && !renderbuffers_.count(name)) {
    renderbufferNames_.insert(name);
    renderbuffers_[name] = RenderbufferObject{};
  }
  renderbuffer_ = name;
  releaseHiddenObjects();
}

void Context::DeleteRenderbuffers(GLsizei n, const GLuint* names) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (!name) continue;
    if (renderbuffer_ == name) renderbuffer_ = 0;
    auto it = renderbuffers_.find(name);
    if (it != renderbuffers_.end()) {
      detachFromBoundFramebuffers(GL_RENDERBUFFER, name);
      // Bound or attached in another context of the group: it stays there (share_group.cpp).
      if (!hideRenderbufferIfUsedElsewhere(name)) {
        const uint64_t bytes = (it->second.texels.size() * sizeof(float) + it->second.stencil.size());
        renderbufferBytes_ -= bytes;
        objectMemory().resize(objectMemory().bytes() - bytes);
        renderbuffers_.erase(it);
      }
    }
    renderbufferNames_.erase(name);
  }
  releaseHiddenObjects();
}

void Context::detachFromBoundFramebuffers(GLenum type, GLuint name) {
  releaseSurface();
  for (GLuint fbo : {drawFbo_, readFbo_}) {
    FramebufferObject* f = fbo ? framebufferObject(fbo) : nullptr;
    if (!f) continue;
    for (FramebufferAttachment* a : {&f->depth, &f->stencil})
      if (a->type == type && a->name == name) *a = FramebufferAttachment{};
    for (FramebufferAttachment& a : f->color)
      if (a.type == type && a.name == name) a = FramebufferAttachment{};
  }
}

GLboolean Context::IsRenderbuffer(GLuint name) {
  VGPU_NOT_IN_BEGIN(GL_FALSE);
  return name && renderbuffers_.count(name) ? GL_TRUE : GL_FALSE;
}

// --- renderbuffer storage -------------------------------------------------------------

void Context::RenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalFormat, GLsizei width,
                                             GLsizei height) {
  VGPU_NOT_IN_BEGIN();
  if (target != GL_RENDERBUFFER) return record(GL_INVALID_ENUM);
  RenderbufferObject rb;
  rb.internalFormat = internalFormat;
  if (isStencilIndexFormat(internalFormat)) {
    rb.format.sized = GL_STENCIL_INDEX8;
    rb.format.base = GL_STENCIL_INDEX;
    rb.format.bits = 8;
    rb.hasStencil = true;
  } else {
    if (!builtins::lookupInternalFormat(GLint(internalFormat), &rb.format)) return record(GL_INVALID_ENUM);
    const bool color = isColorBase(rb.format.base) && rb.format.kind != builtins::InternalFormat::Kind::SNorm;
    if (!color && rb.format.base != GL_DEPTH_COMPONENT) return record(GL_INVALID_ENUM);
    // Numeric sizes 1-4 and the generic compressed formats are no renderbuffer formats.
    if ((internalFormat >= 1 && internalFormat <= 4) ||
        (internalFormat >= GL_COMPRESSED_ALPHA && internalFormat <= GL_COMPRESSED_RGBA))
      return record(GL_INVALID_ENUM);
    rb.hasDepth = rb.format.base == GL_DEPTH_COMPONENT;
    rb.hasStencil = builtins::isDepthStencilFormat(rb.format.sized);
  }
  if (width < 0 || height < 0 || width > kMaxRenderbufferSize || height > kMaxRenderbufferSize)
    return record(GL_INVALID_VALUE);
  if (samples < 0 || samples > raster::kMaxSamples) return record(GL_INVALID_VALUE);
  if (!renderbuffer_) return record(GL_INVALID_OPERATION);
  RenderbufferObject& old = renderbuffers_[renderbuffer_];
  releaseSurface();
  rb.samples = samples > 0 ? raster::kMaxSamples : 0;
  const size_t n = size_t(width) * size_t(height) * size_t(std::max(1, rb.samples));
  const uint64_t oldBytes = old.texels.size() * sizeof(float) + old.stencil.size();
  const uint64_t bytes = (rb.format.base == GL_STENCIL_INDEX ? 0 : n * 4 * sizeof(float)) + (rb.hasStencil ? n : 0);
  if (!holdObjectMemory(objectMemory().bytes() - oldBytes + bytes, bytes,
                  "a " + std::to_string(width) + "x" + std::to_string(height) +
                      (rb.samples ? " multisampled renderbuffer" : " renderbuffer")))
    return;
  rb.width = width;
  rb.height = height;
  // The contents are undefined; they start as zero (depth 0, colour expanded like a texel).
  if (rb.format.base != GL_STENCIL_INDEX) {
    rb.texels.assign(n * 4, 0.0f);
    const std::array<bool, 4> ch = channelsOf(rb.format.base);
    if (!ch[3] && !rb.hasDepth)
      for (size_t i = 0; i < n; ++i) rb.texels[i * 4 + 3] = 1.0f;
    if (rb.hasDepth)
      for (size_t i = 0; i < n; ++i) rb.texels[i * 4 + 3] = 1.0f;
  }
  if (rb.hasStencil) rb.stencil.assign(n, 0);
  renderbufferBytes_ = renderbufferBytes_ - oldBytes + bytes;
  old = std::move(rb);
}

void Context::GetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  if (target != GL_RENDERBUFFER) return record(GL_INVALID_ENUM);
  if (!renderbuffer_) return record(GL_INVALID_OPERATION);
  const RenderbufferObject& rb = renderbuffers_[renderbuffer_];
  const std::array<bool, 4> ch = channelsOf(rb.format.base);
  const GLint colorBits = rb.width == 0 ? 0 : rb.format.bits;
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH: *params = rb.width; return;
    case GL_RENDERBUFFER_HEIGHT: *params = rb.height; return;
    case GL_RENDERBUFFER_INTERNAL_FORMAT: *params = GLint(rb.internalFormat); return;
    case GL_RENDERBUFFER_SAMPLES: *params = rb.samples; return;
    case GL_RENDERBUFFER_RED_SIZE: *params = ch[0] ? colorBits : 0; return;
    case GL_RENDERBUFFER_GREEN_SIZE: *params = ch[1] ? colorBits : 0; return;
    case GL_RENDERBUFFER_BLUE_SIZE: *params = ch[2] ? colorBits : 0; return;
    case GL_RENDERBUFFER_ALPHA_SIZE: *params = ch[3] ? colorBits : 0; return;
    case GL_RENDERBUFFER_DEPTH_SIZE: *params = rb.hasDepth && rb.width ? rb.format.bits : 0; return;
    case GL_RENDERBUFFER_STENCIL_SIZE: *params = rb.hasStencil && rb.width ? 8 : 0; return;
    default: return record(GL_INVALID_ENUM);
  }
}

// --- attachments ----------------------------------------------------------------------

FramebufferAttachment* Context::attachmentPoint(FramebufferObject& f, GLenum attachment) {
  const int i = colorIndexOf(attachment);
  if (i >= 0) return &f.color[size_t(i)];
  if (attachment == GL_DEPTH_ATTACHMENT) return &f.depth;
  if (attachment == GL_STENCIL_ATTACHMENT) return &f.stencil;
  return nullptr;
}

void Context::FramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum rbTarget, GLuint renderbuffer) {
  VGPU_NOT_IN_BEGIN();
  if (!isFramebufferTarget(target)) return record(GL_INVALID_ENUM);
  const GLuint name = target == GL_READ_FRAMEBUFFER ? readFbo_ : drawFbo_;
  FramebufferObject* f = name ? framebufferObject(name) : nullptr;
  if (!f) return record(GL_INVALID_OPERATION);
  if (attachment != GL_DEPTH_STENCIL_ATTACHMENT && !attachmentPoint(*f, attachment)) return record(GL_INVALID_ENUM);
  if (rbTarget != GL_RENDERBUFFER) return record(GL_INVALID_ENUM);
  if (renderbuffer && !renderbuffers_.count(renderbuffer)) return record(GL_INVALID_OPERATION);
  releaseSurface();
  FramebufferAttachment a;
  if (renderbuffer) {
    a.type = GL_RENDERBUFFER;
    a.name = renderbuffer;
  }
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) f->depth = f->stencil = a;
  else *attachmentPoint(*f, attachment) = a;
  releaseHiddenObjects();
}

void Context::FramebufferTexture(int dims, GLenum target, GLenum attachment, GLenum imageTarget, GLuint texture,
                                 GLint level, GLint layer) {
  VGPU_NOT_IN_BEGIN();
  if (!isFramebufferTarget(target)) return record(GL_INVALID_ENUM);
  const GLuint name = target == GL_READ_FRAMEBUFFER ? readFbo_ : drawFbo_;
  FramebufferObject* f = name ? framebufferObject(name) : nullptr;
  if (!f) return record(GL_INVALID_OPERATION);
  if (attachment != GL_DEPTH_STENCIL_ATTACHMENT && !attachmentPoint(*f, attachment)) return record(GL_INVALID_ENUM);
  FramebufferAttachment a;
  if (texture) {
    auto it = textures_.find(texture);
    if (it == textures_.end()) return record(GL_INVALID_OPERATION);
    const GLenum kind = it->second->target();
    if (dims == 0) {
      imageTarget = kind;
      if (kind != GL_TEXTURE_3D) return record(GL_INVALID_OPERATION);
    } else {
      const bool face = imageTarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && imageTarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
      const bool known = imageTarget == GL_TEXTURE_1D || imageTarget == GL_TEXTURE_2D ||
                         imageTarget == GL_TEXTURE_3D || face;
      if (!known) return record(GL_INVALID_ENUM);
      const bool fits = (dims == 1 && imageTarget == GL_TEXTURE_1D) ||
                        (dims == 2 && (imageTarget == GL_TEXTURE_2D || face)) ||
                        (dims == 3 && imageTarget == GL_TEXTURE_3D);
      if (!fits) return record(GL_INVALID_OPERATION);
      if ((face ? GLenum(GL_TEXTURE_CUBE_MAP) : imageTarget) != kind) return record(GL_INVALID_OPERATION);
    }
    const int maxLevels = kind == GL_TEXTURE_3D ? builtins::kMax3DTextureLevels : builtins::kMaxTextureLevels;
    if (level < 0 || level >= maxLevels) return record(GL_INVALID_VALUE);
    if (kind == GL_TEXTURE_3D && (layer < 0 || layer >= 2048)) return record(GL_INVALID_VALUE);
    a.type = GL_TEXTURE;
    a.name = texture;
    a.level = level;
    a.imageTarget = imageTarget;
    a.layer = kind == GL_TEXTURE_3D ? layer : 0;
  }
  releaseSurface();
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) f->depth = f->stencil = a;
  else *attachmentPoint(*f, attachment) = a;
  releaseHiddenObjects();  // the attachment replaced may have been a deleted renderbuffer's last use
}

namespace {

// The image an attachment names; false when it names none (deleted, or an undefined level).
bool imageOf(const FramebufferAttachment& a, std::map<GLuint, std::unique_ptr<builtins::Texture>>& textures,
             std::map<GLuint, RenderbufferObject>& renderbuffers, Image* out) {
  *out = Image{};
  if (a.type == GL_RENDERBUFFER) {
    auto it = renderbuffers.find(a.name);
    if (it == renderbuffers.end()) return false;
    RenderbufferObject& rb = it->second;
    out->width = rb.width, out->height = rb.height;
    out->format = rb.format;
    out->depth = rb.hasDepth, out->stencil = rb.hasStencil;
    out->renderbuffer = &rb;
    out->texels = rb.texels.empty() ? nullptr : rb.texels.data();
    out->samples = rb.samples;
    return rb.width > 0 && rb.height > 0;
  }
  if (a.type != GL_TEXTURE) return false;
  auto it = textures.find(a.name);
  if (it == textures.end()) return false;
  builtins::Texture& t = *it->second;
  const int face = t.target() == GL_TEXTURE_CUBE_MAP ? int(a.imageTarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X) : 0;
  const builtins::TextureLevel& lv = t.level(face, a.level);
  if (!lv.defined() || a.layer >= lv.depth) return false;
  out->width = lv.width, out->height = lv.height;
  out->format = lv.format;
  out->depth = lv.format.base == GL_DEPTH_COMPONENT;
  out->stencil = builtins::isDepthStencilFormat(lv.format.sized);
  out->texture = &t;
  out->imageTarget = a.imageTarget;
  out->level = a.level;
  out->layer = a.layer;
  out->texels = lv.texels.data() + size_t(a.layer) * size_t(lv.width) * size_t(lv.height) * 4;
  return true;
}

}  // namespace

GLenum Context::framebufferStatus(GLuint name) {
  if (name == 0) return GL_FRAMEBUFFER_COMPLETE;
  FramebufferObject* f = framebufferObject(name);
  if (!f) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
  bool any = false, sawFloat = false, sawFixed = false;
  int samples = -1;  // of the first image; every other must have as many (GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE)
  bool mixedSamples = false;
  Image img;
  auto sampleCount = [&](const Image& im) {
    if (samples < 0) samples = im.samples;
    else if (samples != im.samples) mixedSamples = true;
  };
  for (const FramebufferAttachment& a : f->color) {
    if (a.type == GL_NONE) continue;
    any = true;
    if (!imageOf(a, textures_, renderbuffers_, &img)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
    sampleCount(img);
    if (!isColorBase(img.format.base) || img.format.kind == builtins::InternalFormat::Kind::SNorm)
      return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
    (isFloatKind(img.format) ? sawFloat : sawFixed) = true;
  }
  if (f->depth.type != GL_NONE) {
    any = true;
    if (!imageOf(f->depth, textures_, renderbuffers_, &img) || !img.depth) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
    sampleCount(img);
  }
  if (f->stencil.type != GL_NONE) {
    any = true;
    if (!imageOf(f->stencil, textures_, renderbuffers_, &img) || !img.stencil)
      return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
    sampleCount(img);
  }
  if (!any) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
  for (GLenum b : f->drawBuffers)
    if (b != GL_NONE && f->color[size_t(colorIndexOf(b))].type == GL_NONE) return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
  if (f->readBuffer != GL_NONE && f->color[size_t(colorIndexOf(f->readBuffer))].type == GL_NONE)
    return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
  if (mixedSamples) return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
  // One surface holds the colour attachments in one format; textures keep no stencil indices.
  if (sawFloat && sawFixed) return GL_FRAMEBUFFER_UNSUPPORTED;
  if (f->stencil.type == GL_TEXTURE) return GL_FRAMEBUFFER_UNSUPPORTED;
  return GL_FRAMEBUFFER_COMPLETE;
}

GLenum Context::CheckFramebufferStatus(GLenum target) {
  VGPU_NOT_IN_BEGIN(0);
  if (!isFramebufferTarget(target)) {
    record(GL_INVALID_ENUM);
    return 0;
  }
  return framebufferStatus(target == GL_READ_FRAMEBUFFER ? readFbo_ : drawFbo_);
}

void Context::GetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  if (!isFramebufferTarget(target)) return record(GL_INVALID_ENUM);
  const GLuint name = target == GL_READ_FRAMEBUFFER ? readFbo_ : drawFbo_;
  if (name == 0) {
    // The window: one colour buffer (front and back), depth and stencil.
    const bool color = attachment == GL_FRONT_LEFT || attachment == GL_BACK_LEFT || attachment == GL_FRONT ||
                       attachment == GL_BACK;
    if (!color && attachment != GL_DEPTH && attachment != GL_STENCIL) return record(GL_INVALID_ENUM);
    const bool floatColor = fb_->format() == raster::ColorFormat::RGBA32F;
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: *params = GL_FRAMEBUFFER_DEFAULT; return;
      case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
      case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
        *params = color ? (floatColor ? 32 : 8) : 0;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: *params = attachment == GL_DEPTH ? 24 : 0; return;
      case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *params = attachment == GL_STENCIL ? 8 : 0; return;
      case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        *params = color && floatColor ? GL_FLOAT : GL_UNSIGNED_NORMALIZED;
        if (attachment == GL_STENCIL) *params = GL_UNSIGNED_INT;
        return;
      case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *params = GL_LINEAR; return;
      default: return record(GL_INVALID_ENUM);
    }
  }
  FramebufferObject& f = framebuffers_[name];
  const FramebufferAttachment* a = nullptr;
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
    if (f.depth.type != f.stencil.type || f.depth.name != f.stencil.name) return record(GL_INVALID_OPERATION);
    a = &f.depth;
  } else {
    a = attachmentPoint(f, attachment);
    if (!a) return record(GL_INVALID_ENUM);
  }
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) {
    *params = GLint(a->type);
    return;
  }
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) {
    *params = GLint(a->type == GL_RENDERBUFFER ? publicRenderbufferName(a->name) : a->name);
    return;
  }
  if (a->type == GL_NONE) return record(GL_INVALID_ENUM);
  const bool tex = a->type == GL_TEXTURE;
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
      if (!tex) return record(GL_INVALID_ENUM);
      *params = a->level;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
      if (!tex) return record(GL_INVALID_ENUM);
      *params = a->imageTarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a->imageTarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
                    ? GLint(a->imageTarget) : 0;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
      if (!tex) return record(GL_INVALID_ENUM);
      *params = a->layer;
      return;
    default: break;
  }
  Image img;
  const bool defined = imageOf(*a, textures_, renderbuffers_, &img);
  const std::array<bool, 4> ch = channelsOf(img.format.base);
  const bool isStencil = attachment == GL_STENCIL_ATTACHMENT;
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: *params = defined && ch[0] ? img.format.bits : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: *params = defined && ch[1] ? img.format.bits : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: *params = defined && ch[2] ? img.format.bits : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: *params = defined && ch[3] ? img.format.bits : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: *params = defined && img.depth ? img.format.bits : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *params = defined && img.stencil ? 8 : 0; return;
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
      if (isStencil) *params = GL_UNSIGNED_INT;
      else if (img.format.base == GL_DEPTH_COMPONENT && img.format.kind == builtins::InternalFormat::Kind::Float)
        *params = GL_FLOAT;
      else *params = isFloatKind(img.format) ? GL_FLOAT : GL_UNSIGNED_NORMALIZED;
      return;
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *params = GL_LINEAR; return;
    default: return record(GL_INVALID_ENUM);
  }
}

// --- draw and read buffers ------------------------------------------------------------

void Context::updateColorWrites() {
  if (drawFbo_ == 0) {
    draw_.colorWrites = drawBuffer_ != GL_NONE;
    return;
  }
  const FramebufferObject* f = framebufferObject(drawFbo_);
  bool any = false;
  if (f)
    for (GLenum b : f->drawBuffers) any = any || b != GL_NONE;
  draw_.colorWrites = any;
}

void Context::DrawBuffers(GLsizei n, const GLenum* buffers) {
  VGPU_NOT_IN_BEGIN();
  if (n < 0 || n > raster::kMaxColorAttachments) return record(GL_INVALID_VALUE);
  if (n > 0 && !buffers) return record(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i)
    for (GLsizei j = 0; j < i; ++j)
      if (buffers[i] != GL_NONE && buffers[i] == buffers[j]) return record(GL_INVALID_OPERATION);
  if (drawFbo_ == 0) {
    // The window's one colour buffer can be draw buffer 0 only.
    for (GLsizei i = 0; i < n; ++i) {
      const GLenum b = buffers[i];
      if (b == GL_NONE) continue;
      if (b == GL_FRONT || b == GL_BACK || b == GL_LEFT || b == GL_RIGHT || b == GL_FRONT_AND_BACK ||
          colorIndexOf(b) >= 0)
        return record(GL_INVALID_OPERATION);
      if (b != GL_FRONT_LEFT && b != GL_BACK_LEFT) {
        const bool known = b == GL_FRONT_RIGHT || b == GL_BACK_RIGHT || (b >= GL_AUX0 && b <= GL_AUX3);
        return record(known ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
      }
      if (i > 0) return record(GL_INVALID_OPERATION);
    }
    drawBuffer_ = n > 0 ? buffers[0] : GL_NONE;
    updateColorWrites();
    return;
  }
  for (GLsizei i = 0; i < n; ++i) {
    const GLenum b = buffers[i];
    if (b == GL_NONE || colorIndexOf(b) >= 0) continue;
    const bool windowName = b == GL_FRONT || b == GL_BACK || b == GL_LEFT || b == GL_RIGHT ||
                            b == GL_FRONT_AND_BACK || b == GL_FRONT_LEFT || b == GL_FRONT_RIGHT ||
                            b == GL_BACK_LEFT || b == GL_BACK_RIGHT || (b >= GL_AUX0 && b <= GL_AUX3);
    return record(windowName ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
  }
  releaseSurface();
  FramebufferObject& f = framebuffers_[drawFbo_];
  f.drawBuffers.fill(GL_NONE);
  for (GLsizei i = 0; i < n; ++i) f.drawBuffers[size_t(i)] = buffers[i];
  updateColorWrites();
}

// --- the surface ----------------------------------------------------------------------

std::unique_ptr<raster::Framebuffer> Context::buildSurface(const FramebufferObject& f,
                                                           const std::array<int, raster::kMaxColorAttachments>& slots,
                                                           int count) {
  // The framebuffer is as large as its smallest image (GL_ARB_framebuffer_object).
  int w = kMaxRenderbufferSize, h = kMaxRenderbufferSize;
  bool floatColor = false;
  int samples = 1;  // a complete framebuffer's images all have as many
  Image img;
  auto consider = [&](const FramebufferAttachment& a) {
    if (a.type != GL_NONE && imageOf(a, textures_, renderbuffers_, &img)) {
      w = std::min(w, img.width);
      h = std::min(h, img.height);
      samples = std::max(samples, img.samples);
    }
  };
  for (const FramebufferAttachment& a : f.color) consider(a);
  consider(f.depth);
  consider(f.stencil);
  for (int i = 0; i < count; ++i)
    if (slots[size_t(i)] >= 0 && imageOf(f.color[size_t(slots[size_t(i)])], textures_, renderbuffers_, &img))
      floatColor = floatColor || isFloatKind(img.format);
  const uint64_t bytes =
      uint64_t(w) * uint64_t(h) * uint64_t(samples) * (uint64_t(count) * (floatColor ? 16 : 4) + 4);
  MemoryReservation check;
  if (!reserveTransient(&check, bytes, "the " + std::to_string(w) + "x" + std::to_string(h) + " image of a framebuffer object"))
    return nullptr;
  auto s = std::make_unique<raster::Framebuffer>(w, h, floatColor ? raster::ColorFormat::RGBA32F : raster::ColorFormat::RGBA8,
                                                 std::max(1, count), samples);
  const size_t n = size_t(w) * size_t(h);
  // Sample k of an image's texel (x, y); single-sampled images (textures) have one plane.
  auto texel = [](const Image& im, int k, int x, int y) {
    const size_t plane = im.samples > 1 ? size_t(k) * size_t(im.width) * size_t(im.height) : 0;
    return plane + size_t(y) * size_t(im.width) + size_t(x);
  };
  for (int i = 0; i < count; ++i) {
    if (slots[size_t(i)] < 0 || !imageOf(f.color[size_t(slots[size_t(i)])], textures_, renderbuffers_, &img) || !img.texels)
      continue;
    for (int k = 0; k < samples; ++k)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float* t = img.texels + texel(img, k, x, y) * 4;
          const size_t p = size_t(k) * n + size_t(y) * size_t(w) + size_t(x);
          if (floatColor) {
            std::copy(t, t + 4, s->color32f(i) + p * 4);
          } else if (builtins::isSrgb(img.format)) {
            // The image keeps linear values; the framebuffer holds what is stored, the encodings
            // (GL 2.1 has no sRGB conversion of framebuffer writes: written bytes are stored as
            // they are, and read back so).
            uint8_t* q = reinterpret_cast<uint8_t*>(s->color8(i) + p);
            for (int c = 0; c < 3; ++c) q[c] = builtins::linearToSrgb(t[c]);
            q[3] = uint8_t(std::lround(std::clamp(t[3], 0.0f, 1.0f) * 255.0f));
          } else {
            uint8_t* q = reinterpret_cast<uint8_t*>(s->color8(i) + p);
            for (int c = 0; c < 4; ++c) q[c] = uint8_t(std::lround(std::clamp(t[c], 0.0f, 1.0f) * 255.0f));
          }
        }
  }
  uint32_t* ds = s->depthStencil();
  std::fill_n(ds, n * size_t(samples), raster::Framebuffer::quantizeDepth(1.0));
  if (f.depth.type != GL_NONE && imageOf(f.depth, textures_, renderbuffers_, &img) && img.texels)
    for (int k = 0; k < samples; ++k)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float d = img.texels[texel(img, k, x, y) * 4];
          uint32_t& v = ds[size_t(k) * n + size_t(y) * size_t(w) + size_t(x)];
          v = (v & 0xff000000u) | raster::Framebuffer::quantizeDepth(std::clamp(double(d), 0.0, 1.0));
        }
  if (f.stencil.type != GL_NONE && imageOf(f.stencil, textures_, renderbuffers_, &img) && img.renderbuffer)
    for (int k = 0; k < samples; ++k)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          uint32_t& v = ds[size_t(k) * n + size_t(y) * size_t(w) + size_t(x)];
          v = (v & 0x00ffffffu) | (uint32_t(img.renderbuffer->stencil[texel(img, k, x, y)]) << 24);
        }
  return s;
}

void Context::writeBackSurface(const FramebufferObject& f, const raster::Framebuffer& s,
                               const std::array<int, raster::kMaxColorAttachments>& slots, int count) {
  const int w = s.width(), h = s.height();
  const size_t n = size_t(w) * size_t(h);
  Image img;
  // Sample k of the surface into the image's plane k, quantised to the image's format as a
  // texture image of it would be.
  auto store = [&](const Image& im, int k, GLenum format, GLenum type, const void* values) {
    builtins::PixelUnpack unpack;
    unpack.alignment = 1;
    if (im.texture) {
      record(im.texture->subImage(im.imageTarget, im.level, 0, 0, im.layer, w, h, 1, format, type, values, unpack));
      return;
    }
    RenderbufferObject& rb = *im.renderbuffer;
    std::vector<float> texels;
    if (builtins::convertPixels(rb.format, w, h, 1, format, type, values, unpack, &texels)) return;
    const size_t plane = size_t(k) * size_t(rb.width) * size_t(rb.height) * 4;
    for (int y = 0; y < h; ++y)
      std::copy_n(&texels[size_t(y) * size_t(w) * 4], size_t(w) * 4, &rb.texels[plane + size_t(y) * size_t(rb.width) * 4]);
  };
  const int samples = s.samples();
  // An RGBA8 surface's bytes go as GL_UNSIGNED_BYTE pixels: their conversion (byte / 255) is the
  // float readColor gives, so the texels are those of the float path, with a quarter of the data.
  const bool bytes = s.format() == raster::ColorFormat::RGBA8;
  for (int i = 0; i < count; ++i) {
    if (slots[size_t(i)] < 0 || !imageOf(f.color[size_t(slots[size_t(i)])], textures_, renderbuffers_, &img)) continue;
    std::vector<float> values(bytes ? 0 : n * 4);
    std::vector<uint8_t> bytesOf(bytes ? n * 4 : 0);
    for (int k = 0; k < samples; ++k) {
      if (bytes) {
        s.readColor(i, 0, 0, w, h, bytesOf.data(), k);
        store(img, k, GL_RGBA, GL_UNSIGNED_BYTE, bytesOf.data());
      } else {
        s.readColor(i, 0, 0, w, h, values.data(), k);
        store(img, k, GL_RGBA, GL_FLOAT, values.data());
      }
    }
  }
  if (f.depth.type != GL_NONE && imageOf(f.depth, textures_, renderbuffers_, &img)) {
    std::vector<float> values(n);
    for (int k = 0; k < samples; ++k) {
      s.readDepth(0, 0, w, h, values.data(), k);
      store(img, k, GL_DEPTH_COMPONENT, GL_FLOAT, values.data());
    }
  }
  if (f.stencil.type != GL_NONE && imageOf(f.stencil, textures_, renderbuffers_, &img) && img.renderbuffer) {
    std::vector<uint8_t> values(n);
    for (int k = 0; k < samples; ++k) {
      s.readStencil(0, 0, w, h, values.data(), k);
      const size_t plane = size_t(k) * size_t(img.width) * size_t(img.height);
      for (int y = 0; y < h; ++y)
        std::copy_n(&values[size_t(y) * size_t(w)], size_t(w), &img.renderbuffer->stencil[plane + size_t(y) * size_t(img.width)]);
    }
  }
}

raster::Framebuffer* Context::drawTarget() {
  if (drawFbo_ == 0) return fb_.get();
  if (!surface_) {
    if (framebufferStatus(drawFbo_) != GL_FRAMEBUFFER_COMPLETE) return nullptr;
    const FramebufferObject& f = framebuffers_[drawFbo_];
    surfaceCount_ = 1;
    surfaceSlots_.fill(-1);
    for (int i = 0; i < raster::kMaxColorAttachments; ++i) {
      const GLenum b = f.drawBuffers[size_t(i)];
      if (b == GL_NONE) continue;
      surfaceSlots_[size_t(i)] = colorIndexOf(b);
      surfaceCount_ = i + 1;
    }
    surface_ = buildSurface(f, surfaceSlots_, surfaceCount_);
    if (!surface_) return nullptr;
    surfaceDirty_ = false;
  }
  surfaceDirty_ = true;
  return surface_.get();
}

void Context::flushSurface() {
  if (!surface_ || !surfaceDirty_) return;
  if (const FramebufferObject* f = framebufferObject(drawFbo_)) writeBackSurface(*f, *surface_, surfaceSlots_, surfaceCount_);
  surfaceDirty_ = false;
}

void Context::releaseSurface() {
  flushSurface();
  surface_.reset();
}

raster::Framebuffer* Context::readTarget(int* colorIndex, bool color) {
  *colorIndex = 0;
  if (readFbo_ == 0) return fb_.get();
  if (framebufferStatus(readFbo_) != GL_FRAMEBUFFER_COMPLETE) return nullptr;
  const FramebufferObject& f = framebuffers_[readFbo_];
  if (color && f.readBuffer == GL_NONE) {
    *colorIndex = -1;
    return nullptr;
  }
  const int attachment = color ? colorIndexOf(f.readBuffer) : -1;
  if (readFbo_ == drawFbo_) {
    const bool dirty = surfaceDirty_;
    raster::Framebuffer* s = drawTarget();
    surfaceDirty_ = dirty;
    if (!s) return nullptr;
    if (!color) return s;
    for (int i = 0; i < surfaceCount_; ++i)
      if (surfaceSlots_[size_t(i)] == attachment) {
        *colorIndex = i;
        return s;
      }
  }
  // The images may be in the draw surface: write them back first.
  flushSurface();
  std::array<int, raster::kMaxColorAttachments> slots;
  slots.fill(-1);
  slots[0] = attachment;
  readSurface_ = buildSurface(f, slots, 1);
  return readSurface_.get();
}

void Context::adjustForTarget(raster::DrawState* state) const {
  if (drawFbo_ == 0) return;
  auto it = framebuffers_.find(drawFbo_);
  if (it == framebuffers_.end()) return;
  if (it->second.depth.type == GL_NONE) state->depthTest = false;
  if (it->second.stencil.type == GL_NONE) state->stencilTest = false;
}

int Context::framebufferSamples(GLuint name) {
  if (name == 0 || framebufferStatus(name) != GL_FRAMEBUFFER_COMPLETE) return 0;
  FramebufferObject& f = framebuffers_[name];
  Image img;
  for (const FramebufferAttachment* a : {&f.depth, &f.stencil})
    if (imageOf(*a, textures_, renderbuffers_, &img)) return img.samples;
  for (const FramebufferAttachment& a : f.color)
    if (imageOf(a, textures_, renderbuffers_, &img)) return img.samples;
  return 0;
}

GLenum Context::checkReadFramebuffer(bool color) {
  if (readFbo_ == 0) return 0;
  if (framebufferStatus(readFbo_) != GL_FRAMEBUFFER_COMPLETE) return GL_INVALID_FRAMEBUFFER_OPERATION;
  // Pixels of a multisampled framebuffer are read only through glBlitFramebuffer (GL 3.0 4.3.2).
  if (framebufferSamples(readFbo_) > 0) return GL_INVALID_OPERATION;
  if (color && framebuffers_[readFbo_].readBuffer == GL_NONE) return GL_INVALID_OPERATION;
  return 0;
}

GLint Context::framebufferBits(GLenum pname) {
  FramebufferObject* f = framebufferObject(drawFbo_);
  if (!f) return 0;
  Image img;
  if (pname == GL_DEPTH_BITS)
    return imageOf(f->depth, textures_, renderbuffers_, &img) && img.depth ? img.format.bits : 0;
  if (pname == GL_STENCIL_BITS) return imageOf(f->stencil, textures_, renderbuffers_, &img) && img.stencil ? 8 : 0;
  const int i = colorIndexOf(f->drawBuffers[0]);
  if (i < 0 || !imageOf(f->color[size_t(i)], textures_, renderbuffers_, &img)) return 0;
  const int channel = pname == GL_RED_BITS ? 0 : pname == GL_GREEN_BITS ? 1 : pname == GL_BLUE_BITS ? 2 : 3;
  return channelsOf(img.format.base)[size_t(channel)] ? img.format.bits : 0;
}

bool Context::readBufferLacksAlpha() {
  if (readFbo_ == 0) return false;
  const FramebufferObject* f = framebufferObject(readFbo_);
  if (!f || f->readBuffer == GL_NONE) return false;
  Image img;
  if (!imageOf(f->color[size_t(colorIndexOf(f->readBuffer))], textures_, renderbuffers_, &img)) return false;
  return !channelsOf(img.format.base)[3];
}

// --- glBlitFramebuffer ----------------------------------------------------------------

void Context::BlitFramebuffer(GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,
                              GLbitfield mask, GLenum filter) {
  VGPU_NOT_IN_BEGIN();
  if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))
    return record(GL_INVALID_VALUE);
  if (filter != GL_NEAREST && filter != GL_LINEAR) return record(GL_INVALID_ENUM);
  if (filter == GL_LINEAR && (mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))) return record(GL_INVALID_OPERATION);
  if (framebufferStatus(readFbo_) != GL_FRAMEBUFFER_COMPLETE || framebufferStatus(drawFbo_) != GL_FRAMEBUFFER_COMPLETE)
    return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  // A multisampled framebuffer on either side: no scaling (a resolve, or a copy of each sample),
  // and as many samples on both when both have them (GL 3.0 section 4.3.2, as Mesa checks it).
  const int readSamples = framebufferSamples(readFbo_), drawSamples = framebufferSamples(drawFbo_);
  if ((readSamples || drawSamples) &&
      (std::abs(int64_t(sx1) - sx0) != std::abs(int64_t(dx1) - dx0) ||
       std::abs(int64_t(sy1) - sy0) != std::abs(int64_t(dy1) - dy0)))
    return record(GL_INVALID_OPERATION);
  if (readSamples && drawSamples && readSamples != drawSamples) return record(GL_INVALID_OPERATION);
  // Depth and stencil are copied between buffers of the same format only.
  auto depthFormat = [&](GLuint name, bool stencil) -> GLenum {
    if (name == 0) return GL_DEPTH24_STENCIL8;
    const FramebufferObject& f = framebuffers_[name];
    const FramebufferAttachment& a = stencil ? f.stencil : f.depth;
    Image img;
    if (a.type == GL_NONE || !imageOf(a, textures_, renderbuffers_, &img)) return GL_NONE;
    return img.format.sized;
  };
  for (bool stencil : {false, true}) {
    if (!(mask & (stencil ? GL_STENCIL_BUFFER_BIT : GL_DEPTH_BUFFER_BIT))) continue;
    const GLenum from = depthFormat(readFbo_, stencil), to = depthFormat(drawFbo_, stencil);
    if (from == GL_NONE || to == GL_NONE) mask &= ~GLbitfield(stencil ? GL_STENCIL_BUFFER_BIT : GL_DEPTH_BUFFER_BIT);
    else if (from != to) return record(GL_INVALID_OPERATION);
  }
  if (mask == 0 || sx0 == sx1 || sy0 == sy1 || dx0 == dx1 || dy0 == dy1) return;
  int readIndex = 0;
  raster::Framebuffer* src = readTarget(&readIndex, (mask & GL_COLOR_BUFFER_BIT) != 0);
  if (!src && readIndex < 0) {
    mask &= ~GLbitfield(GL_COLOR_BUFFER_BIT);  // read buffer GL_NONE: no colour is copied
    src = readTarget(&readIndex, false);
    if (mask == 0) return;
  }
  if (!src) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  // A copy of what is read: the source may be the destination. A multisampled source is resolved
  // (readColor averages each pixel's samples; depth and stencil come from sample 0) unless the
  // destination is multisampled too: then each sample is copied to the same sample.
  const int sw = src->width(), sh = src->height();
  const bool perSample = src->samples() > 1 && drawSamples > 0;
  const bool resolve = src->samples() > 1 && !perSample;
  const int planes = perSample ? src->samples() : 1;
  std::vector<std::vector<float>> color, depth;
  std::vector<std::vector<uint8_t>> stencil;
  color.resize(size_t(planes)), depth.resize(size_t(planes)), stencil.resize(size_t(planes));
  for (int k = 0; k < planes; ++k) {
    const int sample = perSample ? k : -1;
    if (mask & GL_COLOR_BUFFER_BIT) {
      color[size_t(k)].resize(size_t(sw) * size_t(sh) * 4);
      src->readColor(readIndex, 0, 0, sw, sh, color[size_t(k)].data(), sample);
      if (readBufferLacksAlpha())
        for (size_t i = 3; i < color[size_t(k)].size(); i += 4) color[size_t(k)][i] = 1.0f;
    }
    if (mask & GL_DEPTH_BUFFER_BIT) {
      depth[size_t(k)].resize(size_t(sw) * size_t(sh));
      src->readDepth(0, 0, sw, sh, depth[size_t(k)].data(), sample);
    }
    if (mask & GL_STENCIL_BUFFER_BIT) {
      stencil[size_t(k)].resize(size_t(sw) * size_t(sh));
      src->readStencil(0, 0, sw, sh, stencil[size_t(k)].data(), sample);
    }
  }
  raster::Framebuffer* dst = drawTarget();
  if (!dst) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  const int dw = dst->width(), dh = dst->height();
  // The destination rectangle, clipped to the framebuffer and the scissor box: the pixel ownership
  // and scissor tests are the only fragment operations a blit goes through (GL 3.0 section 4.3.2;
  // no write masks).
  int bx0 = std::max(std::min(dx0, dx1), 0), by0 = std::max(std::min(dy0, dy1), 0);
  int bx1 = std::min(std::max(dx0, dx1), dw), by1 = std::min(std::max(dy0, dy1), dh);
  if (draw_.scissorEnable) {
    bx0 = std::max(bx0, draw_.scissor.x), by0 = std::max(by0, draw_.scissor.y);
    bx1 = std::min(bx1, draw_.scissor.x + draw_.scissor.width), by1 = std::min(by1, draw_.scissor.y + draw_.scissor.height);
  }
  if (bx0 >= bx1 || by0 >= by1) return;
  // Destination pixel centre -> source position; a reversed rectangle mirrors the copy.
  const double scaleX = double(sx1 - sx0) / double(dx1 - dx0), scaleY = double(sy1 - sy0) / double(dy1 - dy0);
  const bool floatDst = dst->format() == raster::ColorFormat::RGBA32F;
  uint32_t* ds = dst->depthStencil();
  const bool colorMasked = !draw_.colorWrites;
  const int dstSamples = dst->samples();
  const size_t dplane = dst->planeSize();
  for (int y = by0; y < by1; ++y) {
    const double v = double(sy0) + (double(y) + 0.5 - double(dy0)) * scaleY;
    const int iy = int(std::floor(v));
    for (int x = bx0; x < bx1; ++x) {
      const double u = double(sx0) + (double(x) + 0.5 - double(dx0)) * scaleX;
      const int ix = int(std::floor(u));
      // Pixels whose source lies outside the read framebuffer are not written.
      if (ix < 0 || iy < 0 || ix >= sw || iy >= sh) continue;
      const size_t sp = size_t(iy) * size_t(sw) + size_t(ix);
      // A single-sampled source fills every sample of a multisampled destination.
      for (int k = 0; k < dstSamples; ++k) {
        const size_t ck = perSample ? size_t(k) : 0;
        const size_t dp = size_t(k) * dplane + size_t(y) * size_t(dw) + size_t(x);
        if ((mask & GL_COLOR_BUFFER_BIT) && !colorMasked) {
          const std::vector<float>& cs = color[ck];
          float rgba[4];
          if (filter == GL_NEAREST) {
            std::copy_n(&cs[sp * 4], 4, rgba);
          } else {
            // Bilinear between the four texels around (u, v), clamped to the read framebuffer.
            const double fu = u - 0.5, fv = v - 0.5;
            const int x0 = int(std::floor(fu)), y0 = int(std::floor(fv));
            const double ax = fu - x0, ay = fv - y0;
            auto at = [&](int xx, int yy, int c) {
              xx = std::clamp(xx, 0, sw - 1), yy = std::clamp(yy, 0, sh - 1);
              return double(cs[(size_t(yy) * size_t(sw) + size_t(xx)) * 4 + size_t(c)]);
            };
            for (int c = 0; c < 4; ++c) {
              const double top = at(x0, y0 + 1, c) * (1 - ax) + at(x0 + 1, y0 + 1, c) * ax;
              const double bottom = at(x0, y0, c) * (1 - ax) + at(x0 + 1, y0, c) * ax;
              rgba[c] = float(bottom * (1 - ay) + top * ay);
            }
          }
          for (int i = 0; i < dst->colorCount(); ++i) {
            if (drawFbo_ != 0 && surfaceSlots_[size_t(i)] < 0) continue;
            if (floatDst) {
              std::copy(rgba, rgba + 4, dst->color32f(i) + dp * 4);
            } else {
              // A resolved mean rounds as llvmpipe stores a float colour: to nearest, ties to even.
              uint8_t* q = reinterpret_cast<uint8_t*>(dst->color8(i) + dp);
              for (int c = 0; c < 4; ++c) {
                const float b = std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f;
                q[c] = uint8_t(resolve ? std::nearbyint(b) : std::lround(b));
              }
            }
          }
        }
        if (mask & GL_DEPTH_BUFFER_BIT)
          ds[dp] = (ds[dp] & 0xff000000u) | raster::Framebuffer::quantizeDepth(double(depth[ck][sp]));
        if (mask & GL_STENCIL_BUFFER_BIT) ds[dp] = (ds[dp] & 0x00ffffffu) | (uint32_t(stencil[ck][sp]) << 24);
      }
    }
  }
}

}  // namespace vgpu::ctx
