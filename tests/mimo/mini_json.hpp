// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A minimal JSON reader for the committed reference files (objects, arrays, numbers, strings,
// true/false/null). Test-only; throws std::runtime_error on malformed input.
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mini_json {

struct Value {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  double number = 0;
  bool boolean = false;
  std::string string;
  std::vector<Value> array;
  std::map<std::string, Value> object;

  const Value& operator[](const std::string& key) const {
    auto it = object.find(key);
    if (kind != Kind::object || it == object.end()) throw std::runtime_error("mini_json: no key '" + key + "'");
    return it->second;
  }
  const Value& operator[](std::size_t i) const {
    if (kind != Kind::array || i >= array.size()) throw std::runtime_error("mini_json: bad index");
    return array[i];
  }
  double num() const {
    if (kind != Kind::number) throw std::runtime_error("mini_json: not a number");
    return number;
  }
  std::size_t size() const { return kind == Kind::array ? array.size() : object.size(); }
};

class Parser {
 public:
  explicit Parser(std::string text) : s_(std::move(text)) {}
  Value parse() {
    Value v = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const char* what) { throw std::runtime_error(std::string("mini_json: ") + what + " at " + std::to_string(i_)); }
  void ws() { while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_; }
  bool eat(char c) { ws(); if (i_ < s_.size() && s_[i_] == c) { ++i_; return true; } return false; }
  void expect(char c) { if (!eat(c)) fail("unexpected character"); }
  std::string str() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') { ++i_; if (i_ >= s_.size()) fail("bad escape"); }
      out += s_[i_++];
    }
    expect('"');
    return out;
  }
  Value value() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    Value v;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      v.kind = Value::Kind::object;
      if (eat('}')) return v;
      do { ws(); std::string k = str(); expect(':'); v.object[k] = value(); } while (eat(','));
      expect('}');
    } else if (c == '[') {
      ++i_;
      v.kind = Value::Kind::array;
      if (eat(']')) return v;
      do { v.array.push_back(value()); } while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.kind = Value::Kind::string;
      v.string = str();
    } else if (s_.compare(i_, 4, "true") == 0) { v.kind = Value::Kind::boolean; v.boolean = true; i_ += 4; }
    else if (s_.compare(i_, 5, "false") == 0) { v.kind = Value::Kind::boolean; i_ += 5; }
    else if (s_.compare(i_, 4, "null") == 0) { i_ += 4; }
    else {
      const char* b = s_.c_str() + i_;
      char* e = nullptr;
      v.kind = Value::Kind::number;
      v.number = std::strtod(b, &e);
      if (e == b) fail("bad number");
      i_ += static_cast<std::size_t>(e - b);
    }
    return v;
  }
  std::string s_;
  std::size_t i_ = 0;
};

inline Value parse_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("mini_json: cannot open " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return Parser(ss.str()).parse();
}

}  // namespace mini_json
