#include "render/svg_writer.h"

#include <cmath>
#include <cstdio>

namespace vigil::internal {
namespace {

void WriteAttributes(std::ostringstream& out, const SvgAttributes& attributes) {
  for (const auto& [name, value] : attributes) {
    out << ' ' << name << "=\"" << SvgEscape(value) << '"';
  }
}

}  // namespace

std::string SvgNumber(double value) {
  if (!std::isfinite(value)) return "0";
  char text[64];
  std::snprintf(text, sizeof(text), "%.2f", value);
  std::string s = text;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string SvgJoin(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out.append(part);
  return out;
}

std::string SvgEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width, double height) {
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  Open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
               {"width", SvgNumber(width)},
               {"height", SvgNumber(height)},
               {"viewBox", "0 0 " + SvgNumber(width) + " " + SvgNumber(height)},
               {"font-family", "DejaVu Sans, Helvetica, Arial, sans-serif"}});
}

void SvgWriter::Indent() {
  for (size_t i = 0; i < open_.size(); ++i) out_ << ' ';
}

void SvgWriter::Element(const std::string& tag, const SvgAttributes& attributes,
                        const std::string& text) {
  Indent();
  out_ << '<' << tag;
  WriteAttributes(out_, attributes);
  if (text.empty()) {
    out_ << "/>\n";
  } else {
    out_ << '>' << SvgEscape(text) << "</" << tag << ">\n";
  }
}

void SvgWriter::Open(const std::string& tag, const SvgAttributes& attributes) {
  Indent();
  out_ << '<' << tag;
  WriteAttributes(out_, attributes);
  out_ << ">\n";
  open_.push_back(tag);
}

void SvgWriter::Close() {
  const std::string tag = open_.back();
  open_.pop_back();
  Indent();
  out_ << "</" << tag << ">\n";
}

void SvgWriter::Comment(const std::string& text) {
  Indent();
  std::string safe = text;
  for (size_t at; (at = safe.find("--")) != std::string::npos;) {
    safe.replace(at, 2, "- -");
  }
  out_ << "<!-- " << safe << " -->\n";
}

std::string SvgWriter::Finish() {
  while (!open_.empty()) Close();
  return out_.str();
}

}  // namespace vigil::internal
