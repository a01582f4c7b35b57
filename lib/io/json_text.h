// Streaming JSON text in the layout of nlohmann's dump(1), for files too big
// to hold as a document tree (plans at fleet scale).
#ifndef VIGIL_IO_JSON_TEXT_H_
#define VIGIL_IO_JSON_TEXT_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "io/text_sink.h"

namespace vigil::internal {

// Produces JSON into a fixed buffer handed to a sink whenever it fills (and
// by Flush()), so that memory stays small whatever the size of the text:
// one member or element per line, indented one space per level,
// "key": value, empty containers as [] and {}.  That is nlohmann's dump(1)
// layout (but for Tuple(), which keeps a position on one line), so a tree
// written through Value() and the same tree streamed member by member give
// the same text.  Doubles are written shortest-round-trip (std::to_chars),
// with ".0" on integral values so that they stay floating point for every
// reader; they read back bit for bit.  Non-finite doubles are written null.
class JsonText {
 public:
  explicit JsonText(TextSink sink);
  JsonText(const JsonText&) = delete;
  JsonText& operator=(const JsonText&) = delete;

  void BeginObject() { Open('{'); }
  void EndObject() { Close('}'); }
  void BeginArray() { Open('['); }
  void EndArray() { Close(']'); }
  // The next value is the member `key` of the open object.
  void Key(std::string_view key);

  void Number(double value);
  void Integer(long long value);
  void String(std::string_view text);
  // Key(key) and the value.
  void Number(std::string_view key, double value) {
    Key(key);
    Number(value);
  }
  void Integer(std::string_view key, long long value) {
    Key(key);
    Integer(value);
  }
  void String(std::string_view key, std::string_view text) {
    Key(key);
    String(text);
  }
  // A document tree, laid out as dump(1) would at this depth.
  void Value(const nlohmann::ordered_json& value);
  // An array of doubles, one per line.
  void Numbers(const std::vector<double>& values);
  // A short array of doubles on one line, "[x, y]": a position.
  void Tuple(const double* values, int count);
  // Text outside any value (a final line break).
  void Raw(std::string_view text);

  // Hands what is buffered to the sink; call once the text is complete.
  void Flush();

 private:
  void Open(char bracket);
  void Close(char bracket);
  // Separator, new line and indentation before a value (none after a key).
  void BeforeValue();
  void NewLine(size_t depth);
  void AppendNumber(double value);
  void AppendString(std::string_view text);
  // Room for n more bytes at end_ (flushing first when needed).
  char* Room(size_t n);
  void Put(char c) {
    *Room(1) = c;
    ++end_;
  }

  TextSink sink_;
  std::unique_ptr<char[]> buffer_;
  char* end_;                   // first free byte of buffer_
  std::vector<size_t> counts_;  // values so far in each open container
  bool after_key_ = false;
};

}  // namespace vigil::internal

#endif  // VIGIL_IO_JSON_TEXT_H_
