// Results as bytes between ranks of one job (the same program on the same kind of machine, so
// numbers go as their in-memory bytes, doubles exactly): a writer that appends numbers, flags,
// strings and vectors, and a reader that takes them back in the same order.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace cvs {

class ByteWriter {
 public:
  template <class Number>
    requires std::is_arithmetic_v<Number>
  void put(Number value) {
    const auto* first = reinterpret_cast<const char*>(&value);
    bytes_.append(first, sizeof value);
  }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    bytes_ += text;
  }
  template <class Number>
    requires std::is_arithmetic_v<Number>
  void put(const std::vector<Number>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(Number));
  }
  void put(const std::vector<std::string>& texts) {
    put(static_cast<std::uint64_t>(texts.size()));
    for (const std::string& text : texts) put(text);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class Number>
    requires std::is_arithmetic_v<Number>
  void take(Number& value) {
    std::memcpy(&value, next(sizeof value), sizeof value);
  }
  void take(std::string& text) {
    const std::size_t size = count();
    text.assign(next(size), size);
  }
  template <class Number>
    requires std::is_arithmetic_v<Number>
  void take(std::vector<Number>& values) {
    values.resize(count());
    if (!values.empty()) std::memcpy(values.data(), next(values.size() * sizeof(Number)), values.size() * sizeof(Number));
  }
  void take(std::vector<std::string>& texts) {
    texts.resize(count());
    for (std::string& text : texts) take(text);
  }
  // A length written by put, checked against what is left.
  std::size_t count() {
    std::uint64_t size = 0;
    take(size);
    if (size > bytes_.size() - at_) throw std::runtime_error("bytes from another rank end early");
    return static_cast<std::size_t>(size);
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  const char* next(std::size_t size) {
    if (size > bytes_.size() - at_) throw std::runtime_error("bytes from another rank end early");
    const char* first = bytes_.data() + at_;
    at_ += size;
    return first;
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

} // namespace cvs
