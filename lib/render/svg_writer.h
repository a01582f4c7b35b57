// A minimal SVG writer: elements with escaped attributes and text.
#ifndef VIGIL_RENDER_SVG_WRITER_H_
#define VIGIL_RENDER_SVG_WRITER_H_

#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vigil::internal {

using SvgAttributes = std::vector<std::pair<std::string, std::string>>;

// Compact number: 2 decimals, trailing zeros dropped ("12.5", "3").
std::string SvgNumber(double value);
// Concatenation by appending (GCC 12 warns falsely, -Wrestrict, on chains
// of "literal" + std::string).
std::string SvgJoin(std::initializer_list<std::string_view> parts);
// XML escaping of &, <, >, " and '.
std::string SvgEscape(const std::string& text);

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  // <tag attrs/> or, with text, <tag attrs>text</tag> (text escaped).
  void Element(const std::string& tag, const SvgAttributes& attributes,
               const std::string& text = "");
  // <tag attrs> ... Close().
  void Open(const std::string& tag, const SvgAttributes& attributes = {});
  void Close();
  void Comment(const std::string& text);

  // The document; closes any open elements.
  std::string Finish();

 private:
  void Indent();
  std::ostringstream out_;
  std::vector<std::string> open_;
};

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_SVG_WRITER_H_
