// Indented GLSL text for the fixed-function generators.
#pragma once

#include <string>

namespace vgpu::builtins::detail {

class GlslWriter {
 public:
  GlslWriter& line(const std::string& text = "") {
    if (!text.empty()) out_.append(size_t(indent_) * 4, ' ').append(text);
    out_ += '\n';
    return *this;
  }
  GlslWriter& open(const std::string& text) {
    line(text);
    line("{");
    ++indent_;
    return *this;
  }
  GlslWriter& close(const std::string& suffix = "") {
    --indent_;
    line("}" + suffix);
    return *this;
  }
  const std::string& str() const { return out_; }

 private:
  std::string out_;
  int indent_ = 0;
};

}  // namespace vgpu::builtins::detail
