#include "json_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/detail/conversions/to_chars.hpp>  // the float printing of dump() (Grisu2, round trip)
#include <stdexcept>
#include <utility>

namespace srpctl::gaingen {
namespace {

// The length of the UTF-8 sequence starting at s[i], or 0 when it is not well formed (Unicode 15,
// table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = at(i);
  const auto in = [&](std::size_t k, unsigned lo, unsigned hi) { return k < s.size() && at(k) >= lo && at(k) <= hi; };
  if (b >= 0xC2 && b <= 0xDF) return in(i + 1, 0x80, 0xBF) ? 2 : 0;
  if (b >= 0xE0 && b <= 0xEF) {
    const unsigned lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
    return in(i + 1, lo, hi) && in(i + 2, 0x80, 0xBF) ? 3 : 0;
  }
  if (b >= 0xF0 && b <= 0xF4) {
    const unsigned lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
    return in(i + 1, lo, hi) && in(i + 2, 0x80, 0xBF) && in(i + 3, 0x80, 0xBF) ? 4 : 0;
  }
  return 0;
}

// s as a JSON string, escaped as nlohmann's dump() escapes it without ensure_ascii: the two-character
// escapes for \b \t \n \f \r " and \, \u00xx (lower-case hex) for the other control characters, every
// other character as its own bytes.
void append_quoted(std::string& out, std::string_view s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8_length(s, i);
      if (n == 0) {
        char what[80];
        std::snprintf(what, sizeof what, "design.json: a string is not UTF-8 (byte %zu: 0x%02X)", i, c);
        throw std::invalid_argument(what);
      }
      out.append(s, i, n);
      i += n;
      continue;
    }
    switch (c) {
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        if (c < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
}

[[noreturn]] void misuse(const char* what) { throw std::logic_error(std::string("JsonWriter: ") + what); }

}  // namespace

JsonWriter::JsonWriter(Sink sink, std::size_t chunk_bytes) : sink_(std::move(sink)), chunk_bytes_(chunk_bytes) {
  out_.reserve(2 * chunk_bytes_);
}

void JsonWriter::pass_on_settled_text() {
  // A member of an open object sorted on close may still move, and all that follows it with it.
  std::size_t settled = out_.size();
  for (const Container& c : open_)
    if (c.object && !c.keys_in_order && !c.members.empty()) settled = std::min(settled, c.members.front().begin);
  if (settled < chunk_bytes_) return;
  sink_(std::string_view(out_).substr(0, settled));
  out_.erase(0, settled);
  for (Container& c : open_)
    if (c.object && !c.keys_in_order)
      for (Member& m : c.members) m.begin -= settled;
}

void JsonWriter::new_line(bool comma, std::size_t depth) {
  // One append of a prefix of ",\n" and spaces, not three: a number's line break was as costly as its digits.
  static constexpr std::string_view kBreak =
      ",\n                                                                                                ";
  const std::size_t width = 2 * depth;
  if (width + 2 <= kBreak.size()) {
    out_.append(kBreak.data() + (comma ? 0 : 1), width + (comma ? 2 : 1));
    return;
  }
  if (comma) out_ += ',';
  out_ += '\n';
  out_.append(width, ' ');
}

void JsonWriter::before_value() {
  if (open_.empty()) {
    if (done_) misuse("a second top-level value");
    done_ = true;
    return;
  }
  Container& top = open_.back();
  if (top.object) {
    if (!top.key_pending) misuse("a value in an object without its key");
    top.key_pending = false;
    return;
  }
  new_line(top.count++ > 0, open_.size());
}

void JsonWriter::key(std::string_view k) {
  if (open_.empty() || !open_.back().object) misuse("a key outside an object");
  Container& top = open_.back();
  if (top.key_pending) misuse("a key where a value is due");
  if (top.keys_in_order && !top.members.empty() && !(top.members.back().key < k))
    misuse(("the key \"" + std::string(k) + "\" out of order (after \"" + top.members.back().key + "\")").c_str());
  const bool comma = top.count++ > 0;
  top.members.push_back({std::string(k), out_.size() + (comma ? 2 : 1)});  // after ",\n"
  new_line(comma, open_.size());
  append_quoted(out_, k);
  out_ += ": ";
  top.key_pending = true;
}

// Puts the members of the object being closed in byte order of their keys, as nlohmann's std::map
// holds them. Every member is written at the same depth, so a member's bytes move unchanged; the members
// of the enclosing objects keep their offsets (this object's text keeps its length).
void JsonWriter::sort_members(const Container& c) {
  std::vector<std::size_t> order(c.members.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto by_key = [&](std::size_t a, std::size_t b) { return c.members[a].key < c.members[b].key; };
  std::sort(order.begin(), order.end(), by_key);
  for (std::size_t i = 1; i < order.size(); ++i)
    if (!by_key(order[i - 1], order[i])) misuse(("the key \"" + c.members[order[i]].key + "\" twice").c_str());
  // Members already in their place at the front stay where they are: only the text from the first one
  // out of place on is rewritten (writers put their large members first, in key order, so that they
  // never move).
  std::size_t first = 0;
  while (first < order.size() && order[first] == first) ++first;
  if (first == order.size()) return;
  const std::size_t begin = c.members[first].begin;
  const auto end_of = [&](std::size_t i) {
    return i + 1 < c.members.size() ? c.members[i + 1].begin - 2 : out_.size();
  };
  scratch_.clear();  // one buffer for every object sorted: its pages are touched once
  for (std::size_t i = first; i < order.size(); ++i) {
    if (i > first) scratch_ += ",\n";
    scratch_.append(out_, c.members[order[i]].begin, end_of(order[i]) - c.members[order[i]].begin);
  }
  out_.replace(begin, scratch_.size(), scratch_);
}

void JsonWriter::begin_object(Keys keys) {
  before_value();
  out_ += '{';
  open_.push_back(Container{true, keys == Keys::in_order, 0, false, {}});
}

void JsonWriter::end_object() {
  if (open_.empty() || !open_.back().object) misuse("end_object without an open object");
  if (open_.back().key_pending) misuse("an object closed after a key without its value");
  if (open_.back().count > 0) {
    if (!open_.back().keys_in_order) sort_members(open_.back());
    new_line(false, open_.size() - 1);
  }
  out_ += '}';
  open_.pop_back();
  if (sink_) pass_on_settled_text();
}

void JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  open_.push_back(Container{false, false, 0, false, {}});
}

void JsonWriter::end_array() {
  if (open_.empty() || open_.back().object) misuse("end_array without an open array");
  if (open_.back().count > 0) {
    new_line(false, open_.size() - 1);
  }
  out_ += ']';
  open_.pop_back();
  if (sink_) pass_on_settled_text();
}

void JsonWriter::number(double x) {
  before_value();
  if (!std::isfinite(x)) {
    out_ += "null";
    return;
  }
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, x);
  out_.append(buffer, static_cast<std::size_t>(end - buffer));
}

void JsonWriter::integer(std::int64_t i) {
  before_value();
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, i);
  out_.append(buffer, static_cast<std::size_t>(r.ptr - buffer));
}

void JsonWriter::boolean(bool b) {
  before_value();
  out_ += b ? "true" : "false";
}

void JsonWriter::string(std::string_view s) {
  before_value();
  append_quoted(out_, s);
}

void JsonWriter::null() {
  before_value();
  out_ += "null";
}

std::string JsonWriter::finish() {
  if (!open_.empty()) misuse("finish with a container open");
  if (!done_) misuse("finish without a value");
  std::string text = std::move(out_);
  text += '\n';
  out_.clear();
  done_ = false;
  if (sink_) {
    sink_(text);
    return {};
  }
  return text;
}

}  // namespace srpctl::gaingen
