// Buffers and renderbuffers of a share group (GL 2.1 appendix D): one deleted in a context while
// another context of the group binds it, names it in a vertex array (its own or a pushed one)
// or attaches it to one of its framebuffer objects lives on for that context under a name of its
// own (SharedObjects::kHiddenNames and up, which no glGen* gives), and its old name is free at
// once; it goes when no context uses it. The binding queries report the name the program knew.
#include "context.h"

namespace vgpu::ctx {

namespace {

// Whether a context of `members` other than `self` uses object `name` (`used(context, name)`).
template <class Used>
bool usedElsewhere(const std::vector<Context*>& members, const Context* self, GLuint name, Used used) {
  for (const Context* c : members)
    if (c != self && used(*c, name)) return true;
  return false;
}

// Drops the hidden objects no context of `members` uses (`drop(name)` frees one).
template <class Used, class Drop>
void releaseUnused(std::map<GLuint, GLuint>& hidden, const std::vector<Context*>& members, Used used, Drop drop) {
  for (auto h = hidden.begin(); h != hidden.end();) {
    if (usedElsewhere(members, nullptr, h->first, used)) {
      ++h;
      continue;
    }
    drop(h->first);
    h = hidden.erase(h);
  }
}

}  // namespace

bool Context::bufferUsedBy(GLuint name) const {
  if (arrayBuffer_ == name || elementBuffer_ == name || pixelPackBuffer_ == name || pixelUnpackBuffer_ == name)
    return true;
  for (const AttribArray* a : {&vertexArray_, &normalArray_, &colorArray_, &secondaryColorArray_, &fogCoordArray_,
                               &edgeFlagArray_, &indexArray_})
    if (a->buffer == name) return true;
  for (const AttribArray& a : texCoordArrays_)
    if (a.buffer == name) return true;
  for (const AttribArray& a : generic_)
    if (a.buffer == name) return true;
  return clientStackNamesBuffer(name);
}

void Context::renameBuffer(GLuint from, GLuint to) {
  for (GLuint* b : {&arrayBuffer_, &elementBuffer_, &pixelPackBuffer_, &pixelUnpackBuffer_})
    if (*b == from) *b = to;
  for (AttribArray* a : {&vertexArray_, &normalArray_, &colorArray_, &secondaryColorArray_, &fogCoordArray_,
                         &edgeFlagArray_, &indexArray_})
    if (a->buffer == from) a->buffer = to;
  for (AttribArray& a : texCoordArrays_)
    if (a.buffer == from) a.buffer = to;
  for (AttribArray& a : generic_)
    if (a.buffer == from) a.buffer = to;
  renameBufferInClientStack(from, to);
}

bool Context::hideBufferIfUsedElsewhere(GLuint buffer) {
  auto used = [](const Context& c, GLuint name) { return c.bufferUsedBy(name); };
  if (!usedElsewhere(shared_->members, this, buffer, used)) return false;
  // The deleting context's own references keep the old name, which now names no object (as
  // they did before: GL unbinds them, and a draw from such an array reads nothing).
  const GLuint hidden = shared_->nextHiddenName++;
  shared_->hiddenBuffers[hidden] = buffer;
  for (Context* c : shared_->members)
    if (c != this) c->renameBuffer(buffer, hidden);
  buffers_[hidden] = std::move(buffers_[buffer]);
  buffers_.erase(buffer);
  auto state = bufferState_.find(buffer);
  if (state != bufferState_.end()) {
    bufferState_[hidden] = state->second;
    bufferState_.erase(buffer);
  }
  return true;
}

void Context::releaseHiddenBuffers() {
  releaseUnused(shared_->hiddenBuffers, shared_->members, [](const Context& c, GLuint name) { return c.bufferUsedBy(name); },
                [this](GLuint name) {
                  auto it = buffers_.find(name);
                  if (it != buffers_.end()) {
                    objectMemory().resize(objectMemory().bytes() - it->second.size());
                    buffers_.erase(it);
                  }
                  bufferState_.erase(name);
                });
}

GLuint Context::publicBufferName(GLuint name) const {
  auto it = shared_->hiddenBuffers.find(name);
  return it == shared_->hiddenBuffers.end() ? name : it->second;
}

bool Context::renderbufferUsedBy(GLuint name) const {
  if (renderbuffer_ == name) return true;
  for (const auto& [id, f] : framebuffers_) {
    for (const FramebufferAttachment& a : f.color)
      if (a.type == GL_RENDERBUFFER && a.name == name) return true;
    for (const FramebufferAttachment* a : {&f.depth, &f.stencil})
      if (a->type == GL_RENDERBUFFER && a->name == name) return true;
  }
  return false;
}

void Context::renameRenderbuffer(GLuint from, GLuint to) {
  if (renderbuffer_ == from) renderbuffer_ = to;
  for (auto& [id, f] : framebuffers_) {
    for (FramebufferAttachment& a : f.color)
      if (a.type == GL_RENDERBUFFER && a.name == from) a.name = to;
    for (FramebufferAttachment* a : {&f.depth, &f.stencil})
      if (a->type == GL_RENDERBUFFER && a->name == from) a->name = to;
  }
}

bool Context::hideRenderbufferIfUsedElsewhere(GLuint renderbuffer) {
  auto used = [](const Context& c, GLuint name) { return c.renderbufferUsedBy(name); };
  if (!usedElsewhere(shared_->members, this, renderbuffer, used)) return false;
  const GLuint hidden = shared_->nextHiddenRenderbufferName++;
  shared_->hiddenRenderbuffers[hidden] = renderbuffer;
  for (Context* c : shared_->members)
    if (c != this) c->renameRenderbuffer(renderbuffer, hidden);
  renderbuffers_[hidden] = std::move(renderbuffers_[renderbuffer]);
  renderbuffers_.erase(renderbuffer);
  return true;
}

void Context::releaseHiddenRenderbuffers() {
  releaseUnused(shared_->hiddenRenderbuffers, shared_->members,
                [](const Context& c, GLuint name) { return c.renderbufferUsedBy(name); },
                [this](GLuint name) {
                  auto it = renderbuffers_.find(name);
                  if (it == renderbuffers_.end()) return;
                  const uint64_t bytes = it->second.texels.size() * sizeof(float) + it->second.stencil.size();
                  renderbufferBytes_ -= bytes;
                  objectMemory().resize(objectMemory().bytes() - bytes);
                  renderbuffers_.erase(it);
                });
}

GLuint Context::publicRenderbufferName(GLuint name) const {
  auto it = shared_->hiddenRenderbuffers.find(name);
  return it == shared_->hiddenRenderbuffers.end() ? name : it->second;
}

}  // namespace vgpu::ctx
