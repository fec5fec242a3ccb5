#pragma once
// The names of a network's variables by VarId index, in one character array with an offset per
// name: a name costs its characters and 4 bytes, where a std::string costs 32 (and a heap block
// past 15 characters), a third of what a generated gate held in all.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mvl {

class NameTable {
 public:
  // The characters of all names together stay below this (the offsets are 32-bit).
  static constexpr std::size_t kMaxChars = UINT32_MAX;

  std::size_t size() const { return end_.size(); }
  bool empty() const { return size() == 0; }
  std::size_t chars() const { return chars_.size(); }
  std::string_view operator[](std::size_t i) const {
    const std::uint32_t begin = i == 0 ? 0 : end_[i - 1];
    return {chars_.data() + begin, end_[i] - begin};
  }
  std::string_view back() const { return (*this)[size() - 1]; }

  // false, adding nothing, when the characters would reach kMaxChars.
  bool push_back(std::string_view name) {
    if (name.size() >= kMaxChars - chars_.size()) return false;
    chars_.append(name);
    end_.push_back(static_cast<std::uint32_t>(chars_.size()));
    return true;
  }
  // For lookups in bulk: the cache lines that operator[](i) reads, its offsets first, then (with
  // the offsets cached) its characters.
  void prefetch_offsets(std::size_t i) const { __builtin_prefetch(end_.data() + i - (i != 0)); }
  void prefetch_chars(std::size_t i) const {
    __builtin_prefetch(chars_.data() + (i == 0 ? 0 : end_[i - 1]));
  }
  // The arrays, for the builder's reserve_huge.
  std::string& char_array() { return chars_; }
  std::vector<std::uint32_t>& offset_array() { return end_; }

  // Gives name i the suffix s for every (i, s) of `suffixes`, in increasing i, in one pass over
  // the characters; false, changing nothing, when they would reach kMaxChars.
  bool append_suffixes(std::span<const std::pair<std::uint32_t, std::string>> suffixes) {
    std::size_t extra = 0;
    for (const auto& s : suffixes) extra += s.second.size();
    if (extra >= kMaxChars - chars_.size()) return false;
    std::string chars;
    chars.reserve(chars_.size() + extra);
    std::vector<std::uint32_t> end;
    end.reserve(end_.size());
    auto next = suffixes.begin();
    for (std::size_t i = 0; i < size(); ++i) {
      chars.append((*this)[i]);
      if (next != suffixes.end() && next->first == i) chars.append((next++)->second);
      end.push_back(static_cast<std::uint32_t>(chars.size()));
    }
    chars_ = std::move(chars);
    end_ = std::move(end);
    return true;
  }

 private:
  std::string chars_;
  // Where each name ends: name i is [end_[i-1], end_[i]), the first from 0 (so that a table
  // moved from is an empty one).
  std::vector<std::uint32_t> end_;
};

}  // namespace mvl
