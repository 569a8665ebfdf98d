// Reads one shader_test line: literals, words and numbers with piglit's spellings
// (floats may be given as 0x bit patterns, integers in C syntax).
#pragma once

#include <string>
#include <string_view>

namespace vgpu::shader_test {

class Cursor {
 public:
  explicit Cursor(std::string_view text) : s_(text) {}

  void skipBlanks();
  // Consumes `lit` (after blanks) when the text continues with it.
  bool literal(std::string_view lit);
  // Consumes `lit` only when it is a whole word (followed by a blank or the end).
  bool keyword(std::string_view lit);
  // The next blank-separated word; false at the end.
  bool word(std::string* out);
  // Consumes blanks and the punctuation of tuples: '(' ',' ')'.
  void skipTuplePunctuation();
  bool parseFloat(float* v);    // decimal, inf, nan, or 0xBITS
  bool parseDouble(double* v);  // decimal, or 0xBITS of a double
  bool parseInt(int* v);        // C syntax (0x, 0 octal), wrapped to 32 bits as piglit does
  bool parseUint(unsigned* v);
  bool atEnd();  // only blanks remain
  std::string_view rest() const { return s_.substr(pos_); }

 private:
  std::string token();  // the characters a number may use, without consuming them
  std::string_view s_;
  size_t pos_ = 0;
};

}  // namespace vgpu::shader_test
