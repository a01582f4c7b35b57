#include "io/json_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

namespace vigil::internal {
namespace {

constexpr size_t kBufferBytes = size_t{1} << 20;

}  // namespace

JsonText::JsonText(TextSink sink)
    : sink_(std::move(sink)),
      buffer_(new char[kBufferBytes]),
      end_(buffer_.get()) {}

char* JsonText::Room(size_t n) {
  if (static_cast<size_t>(end_ - buffer_.get()) + n > kBufferBytes) Flush();
  return end_;
}

void JsonText::Flush() {
  if (end_ == buffer_.get()) return;
  sink_(std::string_view(buffer_.get(), end_ - buffer_.get()));
  end_ = buffer_.get();
}

void JsonText::Raw(std::string_view text) {
  while (!text.empty()) {
    const size_t n = std::min(text.size(), kBufferBytes);
    std::memcpy(Room(n), text.data(), n);
    end_ += n;
    text.remove_prefix(n);
  }
}

void JsonText::Key(std::string_view key) {
  BeforeValue();
  AppendString(key);
  Raw(": ");
  after_key_ = true;
}

void JsonText::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (counts_.empty()) return;  // the top-level value
  if (counts_.back()++ > 0) Put(',');
  NewLine(counts_.size());
}

void JsonText::NewLine(size_t depth) {
  char* p = Room(depth + 1);
  *p++ = '\n';
  std::memset(p, ' ', depth);
  end_ = p + depth;
}

void JsonText::Open(char bracket) {
  BeforeValue();
  Put(bracket);
  counts_.push_back(0);
}

void JsonText::Close(char bracket) {
  const size_t count = counts_.back();
  counts_.pop_back();
  if (count > 0) NewLine(counts_.size());
  Put(bracket);
}

void JsonText::AppendNumber(double value) {
  if (!std::isfinite(value)) {
    Raw("null");
    return;
  }
  // The shortest round trip has at most 24 characters
  // (-2.2250738585072014e-308), 26 with ".0".
  char* p = Room(32);
  char* const end = std::to_chars(p, p + 30, value).ptr;
  const bool integral =
      std::find_if(p, end, [](char c) { return c == '.' || c == 'e'; }) == end;
  end_ = end;
  if (integral) {
    *end_++ = '.';
    *end_++ = '0';
  }
}

void JsonText::Number(double value) {
  BeforeValue();
  AppendNumber(value);
}

void JsonText::Integer(long long value) {
  BeforeValue();
  char* p = Room(24);
  end_ = std::to_chars(p, p + 24, value).ptr;
}

void JsonText::AppendString(std::string_view text) {
  Raw(nlohmann::ordered_json(text).dump());  // quoted and escaped
}

void JsonText::String(std::string_view text) {
  BeforeValue();
  AppendString(text);
}

void JsonText::Value(const nlohmann::ordered_json& value) {
  BeforeValue();
  // JSON strings hold no raw line breaks, so every '\n' of the dump is
  // layout: indent it by the current depth.
  const std::string text = value.dump(1);
  const size_t depth = counts_.size();
  size_t from = 0;
  for (size_t nl = text.find('\n'); nl != std::string::npos;
       nl = text.find('\n', from)) {
    Raw(std::string_view(text).substr(from, nl - from));
    NewLine(depth);
    from = nl + 1;
  }
  Raw(std::string_view(text).substr(from));
}

void JsonText::Numbers(const std::vector<double>& values) {
  BeginArray();
  for (const double v : values) Number(v);
  EndArray();
}

void JsonText::Tuple(const double* values, int count) {
  BeforeValue();
  Put('[');
  for (int i = 0; i < count; ++i) {
    if (i > 0) Raw(", ");
    AppendNumber(values[i]);
  }
  Put(']');
}

}  // namespace vigil::internal
