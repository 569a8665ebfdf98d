// Shader and program objects: compile, link (with the fixed function for a
// missing stage), uniform locations with glUniform's type rules, attributes.
#include <algorithm>
#include <cstring>

#include "context.h"

namespace vgpu::ctx {

namespace fe = vgpu::frontend;

GLenum glTypeOf(const fe::Type& t) {
  using B = fe::BaseType;
  switch (t.base) {
    case B::Float:
      if (t.columns == 1) {
        static const GLenum v[] = {GL_FLOAT, GL_FLOAT_VEC2, GL_FLOAT_VEC3, GL_FLOAT_VEC4};
        return v[t.rows - 1];
      } else {
        static const GLenum m[3][3] = {{GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4},
                                       {GL_FLOAT_MAT3x2, GL_FLOAT_MAT3, GL_FLOAT_MAT3x4},
                                       {GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3, GL_FLOAT_MAT4}};
        return m[t.columns - 2][t.rows - 2];
      }
    case B::Int: {
      static const GLenum v[] = {GL_INT, GL_INT_VEC2, GL_INT_VEC3, GL_INT_VEC4};
      return v[t.rows - 1];
    }
    case B::UInt: {
      static const GLenum v[] = {GL_UNSIGNED_INT, GL_UNSIGNED_INT_VEC2, GL_UNSIGNED_INT_VEC3, GL_UNSIGNED_INT_VEC4};
      return v[t.rows - 1];
    }
    case B::Bool: {
      static const GLenum v[] = {GL_BOOL, GL_BOOL_VEC2, GL_BOOL_VEC3, GL_BOOL_VEC4};
      return v[t.rows - 1];
    }
    case B::Sampler1D: return GL_SAMPLER_1D;
    case B::Sampler2D: return GL_SAMPLER_2D;
    case B::Sampler3D: return GL_SAMPLER_3D;
    case B::SamplerCube: return GL_SAMPLER_CUBE;
    case B::Sampler2DRect: return GL_SAMPLER_2D_RECT;
    case B::Sampler1DShadow: return GL_SAMPLER_1D_SHADOW;
    case B::Sampler2DShadow: return GL_SAMPLER_2D_SHADOW;
    case B::Sampler2DRectShadow: return GL_SAMPLER_2D_RECT_SHADOW;
    case B::Sampler1DArray: return GL_SAMPLER_1D_ARRAY;
    case B::Sampler2DArray: return GL_SAMPLER_2D_ARRAY;
    case B::Sampler1DArrayShadow: return GL_SAMPLER_1D_ARRAY_SHADOW;
    case B::Sampler2DArrayShadow: return GL_SAMPLER_2D_ARRAY_SHADOW;
    case B::SamplerCubeShadow: return GL_SAMPLER_CUBE_SHADOW;
    case B::SamplerBuffer: return GL_SAMPLER_BUFFER;
    case B::ISampler1D: return GL_INT_SAMPLER_1D;
    case B::ISampler2D: return GL_INT_SAMPLER_2D;
    case B::ISampler3D: return GL_INT_SAMPLER_3D;
    case B::ISamplerCube: return GL_INT_SAMPLER_CUBE;
    case B::ISampler2DRect: return GL_INT_SAMPLER_2D_RECT;
    case B::ISampler1DArray: return GL_INT_SAMPLER_1D_ARRAY;
    case B::ISampler2DArray: return GL_INT_SAMPLER_2D_ARRAY;
    case B::USampler1D: return GL_UNSIGNED_INT_SAMPLER_1D;
    case B::USampler2D: return GL_UNSIGNED_INT_SAMPLER_2D;
    case B::USampler3D: return GL_UNSIGNED_INT_SAMPLER_3D;
    case B::USamplerCube: return GL_UNSIGNED_INT_SAMPLER_CUBE;
    case B::USampler2DRect: return GL_UNSIGNED_INT_SAMPLER_2D_RECT;
    case B::USampler1DArray: return GL_UNSIGNED_INT_SAMPLER_1D_ARRAY;
    case B::USampler2DArray: return GL_UNSIGNED_INT_SAMPLER_2D_ARRAY;
    default: return 0;
  }
}

std::unique_ptr<StageInstance> makeStageInstance(std::shared_ptr<const fe::Shader> shader, std::string* error) {
  vm::LoadResult loaded = vm::Program::load(shader->spirv);
  if (!loaded.ok()) {
    *error = loaded.error;
    return nullptr;
  }
  auto inst = std::make_unique<StageInstance>();
  inst->shader = shader;
  inst->program = loaded.program;
  const auto& vars = inst->program->variables();
  for (size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].storage != vm::Storage::Uniform) continue;
    StageInstance::UniformVar u;
    u.var = int(i);
    u.id = vars[i].id;
    u.words.assign(vars[i].scalars, 0);
    inst->uniformById[u.id] = inst->uniforms.size();
    inst->uniforms.push_back(std::move(u));
  }
  // GLSL 1.20 initializers are the values a freshly linked program starts with.
  for (const fe::Uniform& u : shader->iface.uniforms) {
    if (u.initializer.empty()) continue;
    uint32_t* words = inst->storage(u.variableId);
    if (!words) continue;
    for (size_t k = 0; k < u.initializer.size(); ++k) {
      uint32_t w;
      if (u.type.base == fe::BaseType::Float) {
        float f = float(u.initializer[k]);
        std::memcpy(&w, &f, 4);
      } else {
        w = uint32_t(int32_t(u.initializer[k]));
      }
      words[u.scalarOffset + k] = w;
    }
  }
  if (!inst->builtinTable.build(shader->iface.uniforms, error)) return nullptr;
  return inst;
}

ShaderObject* Context::shader(GLuint id) {
  auto it = shaders_.find(id);
  return it == shaders_.end() ? nullptr : &it->second;
}

ProgramObject* Context::program(GLuint id) {
  auto it = programs_.find(id);
  return it == programs_.end() ? nullptr : &it->second;
}

GLuint Context::CreateShader(GLenum type) {
  VGPU_NOT_IN_BEGIN(0);
  if (type != GL_VERTEX_SHADER && type != GL_FRAGMENT_SHADER) {
    record(GL_INVALID_ENUM);
    return 0;
  }
  GLuint id = nextName_++;
  shaders_[id].type = type;
  return id;
}

void Context::ShaderSource(GLuint id, const std::vector<std::string>& strings) {
  VGPU_NOT_IN_BEGIN();
  ShaderObject* s = shader(id);
  if (!s) return record(program(id) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  s->strings = strings;
}

void Context::CompileShader(GLuint id) {
  VGPU_NOT_IN_BEGIN();
  ShaderObject* s = shader(id);
  if (!s) return record(program(id) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  std::string text;
  for (const std::string& part : s->strings) text += part;
  fe::Stage stage = s->type == GL_VERTEX_SHADER ? fe::Stage::Vertex : fe::Stage::Fragment;
  // glCompileShader checks one unit on its own; LinkProgram compiles a stage's units together.
  fe::Options options;
  options.compileOnly = true;
  fe::CompileResult r =
      fe::compile(stage, {fe::Source{std::string(fe::stageName(stage)) + " shader", text, 1}}, options);
  s->compiled = r.ok();
  s->log = r.log();
  s->shader = r.shader;
}

void Context::GetShaderiv(GLuint id, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  ShaderObject* s = shader(id);
  if (!s) return record(program(id) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  switch (pname) {
    case GL_SHADER_TYPE: *params = GLint(s->type); break;
    case GL_COMPILE_STATUS: *params = s->compiled; break;
    case GL_DELETE_STATUS: *params = s->deletePending; break;
    case GL_INFO_LOG_LENGTH: *params = s->log.empty() ? 0 : GLint(s->log.size() + 1); break;
    case GL_SHADER_SOURCE_LENGTH: {
      size_t n = 0;
      for (const auto& p : s->strings) n += p.size();
      *params = n ? GLint(n + 1) : 0;
      break;
    }
    default: record(GL_INVALID_ENUM);
  }
}

std::string Context::GetShaderInfoLog(GLuint id) {
  VGPU_NOT_IN_BEGIN("");
  ShaderObject* s = shader(id);
  if (!s) {
    record(GL_INVALID_VALUE);
    return "";
  }
  return s->log;
}

void Context::DeleteShader(GLuint id) {
  VGPU_NOT_IN_BEGIN();
  if (id == 0) return;
  ShaderObject* s = shader(id);
  if (!s) return record(GL_INVALID_VALUE);
  for (auto& [pid, p] : programs_) {
    if (std::find(p.attached.begin(), p.attached.end(), id) != p.attached.end()) {
      s->deletePending = true;
      return;
    }
  }
  shaders_.erase(id);
}

GLuint Context::CreateProgram() {
  VGPU_NOT_IN_BEGIN(0);
  GLuint id = nextName_++;
  programs_[id];
  return id;
}

void Context::AttachShader(GLuint pid, GLuint sid) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  ShaderObject* s = shader(sid);
  if (!p || !s) return record(GL_INVALID_VALUE);
  if (std::find(p->attached.begin(), p->attached.end(), sid) != p->attached.end()) return record(GL_INVALID_OPERATION);
  p->attached.push_back(sid);
}

void Context::DetachShader(GLuint pid, GLuint sid) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  auto it = std::find(p->attached.begin(), p->attached.end(), sid);
  if (it == p->attached.end()) return record(GL_INVALID_OPERATION);
  p->attached.erase(it);
  ShaderObject* s = shader(sid);
  if (s && s->deletePending) shaders_.erase(sid);
}

void Context::BindAttribLocation(GLuint pid, GLuint index, const std::string& name) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  if (name.rfind("gl_", 0) == 0) return record(GL_INVALID_OPERATION);
  p->boundAttribs[name] = index;
}

namespace {

// The GLSL of every compilation unit attached for one stage, linked as one stage.
std::shared_ptr<const fe::Shader> linkStage(const std::vector<const ShaderObject*>& objects, std::string* log) {
  std::vector<fe::Source> units;
  fe::Stage stage = objects[0]->type == GL_VERTEX_SHADER ? fe::Stage::Vertex : fe::Stage::Fragment;
  for (size_t i = 0; i < objects.size(); ++i) {
    std::string text;
    for (const std::string& part : objects[i]->strings) text += part;
    std::string name = std::string(fe::stageName(stage)) + " shader";
    if (objects.size() > 1) name += " " + std::to_string(i + 1);
    units.push_back({name, text, 1});
  }
  fe::CompileResult r = fe::compile(stage, units);
  *log += r.log();
  return r.shader;
}

int attributeSlots(const fe::Variable& v) { return v.type.columns * std::max(1, v.arraySize); }

}  // namespace

void Context::LinkProgram(GLuint pid) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(shader(pid) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  p->linked = false;
  p->log.clear();
  p->stage[0].reset();
  p->stage[1].reset();
  p->slots.clear();
  p->locationByName.clear();
  p->activeUniforms.clear();
  p->activeAttribs.clear();
  p->attribLocation.clear();

  std::vector<const ShaderObject*> objects[2];
  for (GLuint sid : p->attached) {
    const ShaderObject* s = shader(sid);
    if (!s) continue;
    if (!s->compiled) {
      p->log += "error: a " + std::string(s->type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                " shader attached to the program did not compile\n";
      return;
    }
    objects[s->type == GL_VERTEX_SHADER ? 0 : 1].push_back(s);
  }
  if (objects[0].empty() && objects[1].empty()) {
    p->log += "error: no shaders attached to the program\n";
    return;
  }
  std::shared_ptr<const fe::Shader> stages[2];
  for (int s = 0; s < 2; ++s) {
    if (objects[s].empty()) continue;
    stages[s] = linkStage(objects[s], &p->log);
    if (!stages[s]) return;
  }
  fe::LinkResult lr = fe::link(stages[0].get(), stages[1].get());
  p->log += lr.log();
  if (!lr.ok()) return;
  for (int s = 0; s < 2; ++s) {
    if (!stages[s]) continue;
    std::string error;
    p->stage[s] = makeStageInstance(stages[s], &error);
    if (!p->stage[s]) {
      p->log += "error: " + error + "\n";
      return;
    }
  }

  // Uniform locations: one per element of every user leaf, merged across stages by name.
  for (int s = 0; s < 2; ++s) {
    if (!stages[s]) continue;
    for (const fe::Uniform& u : stages[s]->iface.uniforms) {
      if (u.builtin) continue;
      auto found = p->locationByName.find(u.name);
      if (found != p->locationByName.end()) {
        for (int e = 0; e < u.arraySize; ++e)
          p->slots[size_t(found->second + e)].targets.push_back(
              {s, u.variableId, u.scalarOffset + uint32_t(e) * u.elementStride});
        continue;
      }
      int base = int(p->slots.size());
      p->locationByName[u.name] = base;
      for (int e = 0; e < u.arraySize; ++e) {
        UniformSlot slot;
        slot.name = u.name;
        slot.type = u.type;
        slot.element = e;
        slot.arraySize = u.arraySize;
        slot.targets.push_back({s, u.variableId, u.scalarOffset + uint32_t(e) * u.elementStride});
        p->slots.push_back(slot);
      }
      p->activeUniforms.push_back({u.name, glTypeOf(u.type), u.arraySize, base});
    }
  }

  // A 1.20 initializer in one stage gives the program-wide uniform its value in every stage.
  for (int s = 0; s < 2; ++s) {
    if (!stages[s]) continue;
    for (const fe::Uniform& u : stages[s]->iface.uniforms) {
      if (u.builtin || u.initializer.empty()) continue;
      const uint32_t* from = p->stage[s]->storage(u.variableId);
      auto loc = p->locationByName.find(u.name);
      if (!from || loc == p->locationByName.end()) continue;
      for (int e = 0; e < u.arraySize; ++e) {
        for (const UniformSlot::Target& t : p->slots[size_t(loc->second + e)].targets) {
          uint32_t* to = p->stage[t.stage]->storage(t.id);
          if (to && t.stage != s)
            std::memcpy(to + t.offset, from + u.scalarOffset + uint32_t(e) * u.elementStride, 4 * u.elementStride);
        }
      }
    }
  }

  // Attribute locations: bound names first, then the lowest free slots (gl_Vertex aliases 0).
  std::vector<bool> used(generic_.size(), false);
  if (stages[0]) {
    bool vertexUsed = false;
    for (const fe::Variable& v : stages[0]->iface.inputs) vertexUsed = vertexUsed || v.name == "gl_Vertex";
    if (vertexUsed) used[0] = true;
    std::vector<const fe::Variable*> pending;
    for (const fe::Variable& v : stages[0]->iface.inputs) {
      if (v.builtin) {
        p->activeAttribs.push_back({v.name, glTypeOf(v.type), 1, -1});
        continue;
      }
      auto bound = p->boundAttribs.find(v.name);
      if (bound != p->boundAttribs.end()) {
        int loc = int(bound->second);
        if (loc + attributeSlots(v) > int(generic_.size())) {
          p->log += "error: attribute '" + v.name + "' bound to location " + std::to_string(loc) +
                    " does not fit below GL_MAX_VERTEX_ATTRIBS\n";
          return;
        }
        for (int k = 0; k < attributeSlots(v); ++k) used[size_t(loc + k)] = true;
        p->attribLocation[v.name] = loc;
      } else {
        pending.push_back(&v);
      }
    }
    for (const fe::Variable* v : pending) {
      int n = attributeSlots(*v), loc = -1;
      for (int start = 0; start + n <= int(used.size()) && loc < 0; ++start) {
        bool free = true;
        for (int k = 0; k < n; ++k) free = free && !used[size_t(start + k)];
        if (free) loc = start;
      }
      if (loc < 0) {
        p->log += "error: too many vertex attributes (GL_MAX_VERTEX_ATTRIBS is " +
                  std::to_string(generic_.size()) + ")\n";
        return;
      }
      for (int k = 0; k < n; ++k) used[size_t(loc + k)] = true;
      p->attribLocation[v->name] = loc;
    }
    for (const fe::Variable& v : stages[0]->iface.inputs)
      if (!v.builtin) p->activeAttribs.push_back({v.name, glTypeOf(v.type), std::max(1, v.arraySize),
                                                  p->attribLocation[v.name]});
  }
  p->linked = true;
}

void Context::ValidateProgram(GLuint pid) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  p->validated = p->linked;
}

void Context::GetProgramiv(GLuint pid, GLenum pname, GLint* params) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(shader(pid) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
  switch (pname) {
    case GL_LINK_STATUS: *params = p->linked; break;
    case GL_VALIDATE_STATUS: *params = p->validated; break;
    case GL_DELETE_STATUS: *params = p->deletePending; break;
    case GL_INFO_LOG_LENGTH: *params = p->log.empty() ? 0 : GLint(p->log.size() + 1); break;
    case GL_ATTACHED_SHADERS: *params = GLint(p->attached.size()); break;
    case GL_ACTIVE_UNIFORMS: *params = GLint(p->activeUniforms.size()); break;
    case GL_ACTIVE_ATTRIBUTES: *params = GLint(p->activeAttribs.size()); break;
    case GL_ACTIVE_UNIFORM_MAX_LENGTH: {
      size_t n = 0;
      for (const auto& u : p->activeUniforms) n = std::max(n, u.name.size() + 1);
      *params = GLint(n);
      break;
    }
    case GL_ACTIVE_ATTRIBUTE_MAX_LENGTH: {
      size_t n = 0;
      for (const auto& a : p->activeAttribs) n = std::max(n, a.name.size() + 1);
      *params = GLint(n);
      break;
    }
    default: record(GL_INVALID_ENUM);
  }
}

std::string Context::GetProgramInfoLog(GLuint pid) {
  VGPU_NOT_IN_BEGIN("");
  ProgramObject* p = program(pid);
  if (!p) {
    record(GL_INVALID_VALUE);
    return "";
  }
  return p->log;
}

void Context::UseProgram(GLuint pid) {
  VGPU_COMPILED(UseProgram(pid));
  const GLuint old = current_;
  if (pid != 0) {
    ProgramObject* p = program(pid);
    if (!p) return record(shader(pid) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    if (!p->linked) return record(GL_INVALID_OPERATION);
  }
  current_ = pid;
  // A program flagged for deletion goes when no context of the group uses it any more.
  if (ProgramObject* p = program(old); p && old != pid && p->deletePending && !programCurrentElsewhere(old))
    DeleteProgram(old);
}

bool Context::programCurrentElsewhere(GLuint id) const {
  for (const Context* c : shared_->members)
    if (c != this && c->current_ == id) return true;
  return false;
}

void Context::DeleteProgram(GLuint pid) {
  VGPU_NOT_IN_BEGIN();
  if (pid == 0) return;
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  if (pid == current_ || programCurrentElsewhere(pid)) {
    p->deletePending = true;
    return;
  }
  std::vector<GLuint> attached = p->attached;
  programs_.erase(pid);
  for (GLuint sid : attached) {
    ShaderObject* s = shader(sid);
    if (!s || !s->deletePending) continue;
    bool still = false;
    for (auto& [id, other] : programs_)
      still = still || std::find(other.attached.begin(), other.attached.end(), sid) != other.attached.end();
    if (!still) shaders_.erase(sid);
  }
}

GLint Context::GetUniformLocation(GLuint pid, const std::string& rawName) {
  VGPU_NOT_IN_BEGIN(-1);
  ProgramObject* p = program(pid);
  if (!p) {
    record(shader(pid) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    return -1;
  }
  if (!p->linked) {
    record(GL_INVALID_OPERATION);
    return -1;
  }
  if (rawName.rfind("gl_", 0) == 0) return -1;
  auto it = p->locationByName.find(rawName);
  if (it != p->locationByName.end()) return it->second;
  // "a" names element 0 of array "a[0]"; "a[3]" names element 3; "s.m[2]" likewise.
  it = p->locationByName.find(rawName + "[0]");
  if (it != p->locationByName.end()) return it->second;
  if (!rawName.empty() && rawName.back() == ']') {
    size_t open = rawName.rfind('[');
    if (open != std::string::npos && open + 2 <= rawName.size() - 1) {
      std::string digits = rawName.substr(open + 1, rawName.size() - open - 2);
      if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos) {
        long index = std::strtol(digits.c_str(), nullptr, 10);
        auto base = p->locationByName.find(rawName.substr(0, open) + "[0]");
        if (base != p->locationByName.end() && index < p->slots[size_t(base->second)].arraySize)
          return base->second + int(index);
      }
    }
  }
  return -1;
}

GLint Context::GetAttribLocation(GLuint pid, const std::string& name) {
  VGPU_NOT_IN_BEGIN(-1);
  ProgramObject* p = program(pid);
  if (!p) {
    record(shader(pid) ? GL_INVALID_OPERATION : GL_INVALID_VALUE);
    return -1;
  }
  if (!p->linked) {
    record(GL_INVALID_OPERATION);
    return -1;
  }
  auto it = p->attribLocation.find(name);
  return it == p->attribLocation.end() ? -1 : it->second;
}

void Context::GetActiveUniform(GLuint pid, GLuint index, GLint* size, GLenum* type, std::string* name) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  if (index >= p->activeUniforms.size()) return record(GL_INVALID_VALUE);
  const ActiveVariable& u = p->activeUniforms[index];
  *size = u.size;
  *type = u.type;
  *name = u.name;
}

void Context::GetActiveAttrib(GLuint pid, GLuint index, GLint* size, GLenum* type, std::string* name) {
  VGPU_NOT_IN_BEGIN();
  ProgramObject* p = program(pid);
  if (!p) return record(GL_INVALID_VALUE);
  if (index >= p->activeAttribs.size()) return record(GL_INVALID_VALUE);
  const ActiveVariable& a = p->activeAttribs[index];
  *size = a.size;
  *type = a.type;
  *name = a.name;
}

// --- glUniform* -------------------------------------------------------------

UniformSlot* Context::slotFor(GLint location, GLsizei count) {
  ProgramObject* p = program(current_);
  if (!p) {
    record(GL_INVALID_OPERATION);
    return nullptr;
  }
  if (location == -1) return nullptr;  // silently ignored, as GL specifies
  if (count < 0) {
    record(GL_INVALID_VALUE);
    return nullptr;
  }
  if (location < -1 || size_t(location) >= p->slots.size()) {
    record(GL_INVALID_OPERATION);
    return nullptr;
  }
  UniformSlot* slot = &p->slots[size_t(location)];
  if (count > 1 && slot->arraySize == 1) {
    record(GL_INVALID_OPERATION);
    return nullptr;
  }
  return slot;
}

void Context::writeSlot(const UniformSlot& slot, GLsizei count, int components, const uint32_t* words) {
  ProgramObject* p = program(current_);
  int elements = std::min<int>(count, slot.arraySize - slot.element);
  for (const UniformSlot::Target& t : slot.targets) {
    uint32_t* storage = p->stage[t.stage] ? p->stage[t.stage]->storage(t.id) : nullptr;
    if (!storage) continue;
    std::memcpy(storage + t.offset, words, size_t(elements) * size_t(components) * 4);
  }
}

void Context::Uniformfv(GLint location, int components, GLsizei count, const GLfloat* v) {
  if (recordingList()) {
    if (count < 0 || !v) return (void)listSave([=](Context& c) { c.record(GL_INVALID_VALUE); });
    std::vector<GLfloat> copy(v, v + size_t(count) * size_t(components));
    listSave([=, copy = std::move(copy)](Context& c) { c.Uniformfv(location, components, count, copy.data()); });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (count < 0) return record(GL_INVALID_VALUE);
  if (count > 0 && !v) return record(GL_INVALID_VALUE);
  UniformSlot* slot = slotFor(location, count);
  if (!slot) return;
  const fe::Type& t = slot->type;
  if (t.columns != 1 || t.rows != components || fe::isSampler(t.base) ||
      (t.base != fe::BaseType::Float && t.base != fe::BaseType::Bool))
    return record(GL_INVALID_OPERATION);
  std::vector<uint32_t> words(size_t(count) * size_t(components));
  for (size_t i = 0; i < words.size(); ++i) {
    if (t.base == fe::BaseType::Bool) words[i] = v[i] != 0.0f;
    else std::memcpy(&words[i], &v[i], 4);
  }
  writeSlot(*slot, count, components, words.data());
}

void Context::Uniformiv(GLint location, int components, GLsizei count, const GLint* v) {
  if (recordingList()) {
    if (count < 0 || !v) return (void)listSave([=](Context& c) { c.record(GL_INVALID_VALUE); });
    std::vector<GLint> copy(v, v + size_t(count) * size_t(components));
    listSave([=, copy = std::move(copy)](Context& c) { c.Uniformiv(location, components, count, copy.data()); });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (count < 0) return record(GL_INVALID_VALUE);
  if (count > 0 && !v) return record(GL_INVALID_VALUE);
  UniformSlot* slot = slotFor(location, count);
  if (!slot) return;
  const fe::Type& t = slot->type;
  bool sampler = fe::isSampler(t.base);
  if (sampler) {
    if (components != 1) return record(GL_INVALID_OPERATION);
    for (GLsizei i = 0; i < count; ++i)
      if (v[i] < 0 || v[i] >= GLint(units_.size())) return record(GL_INVALID_VALUE);
  } else if (t.columns != 1 || t.rows != components ||
             (t.base != fe::BaseType::Int && t.base != fe::BaseType::Bool)) {
    return record(GL_INVALID_OPERATION);
  }
  std::vector<uint32_t> words(size_t(count) * size_t(components));
  for (size_t i = 0; i < words.size(); ++i)
    words[i] = t.base == fe::BaseType::Bool ? uint32_t(v[i] != 0) : uint32_t(v[i]);
  writeSlot(*slot, count, components, words.data());
}

void Context::Uniformuiv(GLint location, int components, GLsizei count, const GLuint* v) {
  if (recordingList()) {
    if (count < 0 || !v) return (void)listSave([=](Context& c) { c.record(GL_INVALID_VALUE); });
    std::vector<GLuint> copy(v, v + size_t(count) * size_t(components));
    listSave([=, copy = std::move(copy)](Context& c) { c.Uniformuiv(location, components, count, copy.data()); });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (count < 0) return record(GL_INVALID_VALUE);
  if (count > 0 && !v) return record(GL_INVALID_VALUE);
  UniformSlot* slot = slotFor(location, count);
  if (!slot) return;
  const fe::Type& t = slot->type;
  if (t.columns != 1 || t.rows != components || (t.base != fe::BaseType::UInt && t.base != fe::BaseType::Bool))
    return record(GL_INVALID_OPERATION);
  std::vector<uint32_t> words(v, v + size_t(count) * size_t(components));
  if (t.base == fe::BaseType::Bool)
    for (auto& w : words) w = w != 0;
  writeSlot(*slot, count, components, words.data());
}

void Context::UniformMatrixfv(GLint location, int columns, int rows, GLsizei count, GLboolean transpose,
                              const GLfloat* v) {
  if (recordingList()) {
    if (count < 0 || !v) return (void)listSave([=](Context& c) { c.record(GL_INVALID_VALUE); });
    std::vector<GLfloat> copy(v, v + size_t(count) * size_t(columns * rows));
    listSave([=, copy = std::move(copy)](Context& c) { c.UniformMatrixfv(location, columns, rows, count, transpose, copy.data()); });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (count < 0) return record(GL_INVALID_VALUE);
  if (count > 0 && !v) return record(GL_INVALID_VALUE);
  UniformSlot* slot = slotFor(location, count);
  if (!slot) return;
  const fe::Type& t = slot->type;
  if (t.base != fe::BaseType::Float || t.columns != columns || t.rows != rows) return record(GL_INVALID_OPERATION);
  const int n = columns * rows;
  std::vector<uint32_t> words(size_t(count) * size_t(n));
  for (GLsizei e = 0; e < count; ++e) {
    for (int c = 0; c < columns; ++c) {
      for (int r = 0; r < rows; ++r) {
        // Stored column major; a transposed input is row major (rows x columns).
        float f = transpose ? v[e * n + r * columns + c] : v[e * n + c * rows + r];
        std::memcpy(&words[size_t(e * n + c * rows + r)], &f, 4);
      }
    }
  }
  writeSlot(*slot, count, n, words.data());
}

}  // namespace vgpu::ctx
