// A JSON text written as it is produced (internal to srpctl::gaingen: design.json), in exactly the bytes
// nlohmann::json::dump(2) gives for the same value: two-space indentation, one element per line, "[]" and
// "{}" when empty, an object's members in byte order of their keys whatever order they were written in,
// numbers as nlohmann prints them (integers in decimal, doubles in the shortest text that reads back to the
// same bits, NaN and infinities as null), strings escaped as nlohmann escapes them.
//
// Why not nlohmann::json itself: design.json holds some 30 000 numbers (the loops' frequency grids,
// Nyquist and singular value curves), and building the document as a tree of json values first spent as
// long as the loop analysis behind it (a heap node per number). tests/host/gaingen/json_writer_test.cpp
// proves the bytes equal: nlohmann's parse then dump(2) of the output is the identity.
//
// Streamed: given a sink, the writer passes on the text that can no longer move, a chunk at a time, and
// holds only the rest (the members of the open objects that may still be put in key order). An object
// begun with Keys::in_order takes its keys in increasing byte order and so never moves: design.json's
// top level is one, so that each loop's text leaves memory as soon as the loop object closes.
//
// Misuse is an internal error (std::logic_error): a key outside an object or twice in one, a key out of
// order in an in_order object, a value where a key is due, an unclosed container at finish(). A string
// that is not UTF-8 is refused (std::invalid_argument), as nlohmann refuses it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace srpctl::gaingen {

class JsonWriter {
 public:
  /// Room for `expected_bytes` of text up front: a document that grows by doubling copies itself into
  /// fresh memory each time, and on design.json's scale those copies' page faults cost more than the text.
  explicit JsonWriter(std::size_t expected_bytes = 0) { out_.reserve(expected_bytes); }

  /// Streamed to `sink` in chunks of at least `chunk_bytes` (the last one shorter); finish() returns "".
  using Sink = std::function<void(std::string_view)>;
  explicit JsonWriter(Sink sink, std::size_t chunk_bytes = std::size_t{64} << 10);

  /// How an object's members reach the text: put in key order when it closes, or taken in key order.
  enum class Keys { sorted_on_close, in_order };

  void begin_object(Keys keys = Keys::sorted_on_close);
  void end_object();
  void begin_array();
  void end_array();

  /// The next member's key, inside an object.
  void key(std::string_view k);

  void number(double x);  // null when not finite (JSON has no NaN or infinity)
  void integer(std::int64_t i);
  void boolean(bool b);
  void string(std::string_view s);
  void null();

  /// The document and a final newline (streamed: the rest of it to the sink, and ""); the writer is
  /// empty afterwards.
  std::string finish();

 private:
  struct Member {
    std::string key;
    std::size_t begin;  // the member's first byte (its indentation) in out_
  };
  struct Container {
    bool object;
    bool keys_in_order = false;  // object: Keys::in_order (members never move)
    std::size_t count = 0;
    bool key_pending = false;  // object: key() written, its value not yet
    std::vector<Member> members;
  };

  void before_value();  // separator, newline and indentation, or the pending key's value position
  void new_line(bool comma, std::size_t depth);  // [","] "\n" and the indentation of depth, in one append
  void sort_members(const Container& c);
  void pass_on_settled_text();  // streamed: the text before the first member that may still move, to the sink

  Sink sink_;
  std::size_t chunk_bytes_ = 0;
  std::string out_;
  std::string scratch_;  // sort_members' reordered copy
  std::vector<Container> open_;
  bool done_ = false;  // a top-level value was written
};

}  // namespace srpctl::gaingen
