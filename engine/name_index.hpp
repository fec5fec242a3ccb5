#pragma once
// A set of names by 32-bit id, the names kept by the caller: one flat open-addressing table of ids
// (linear probing, at most 0.7 full), so indexing a million names costs 6 to 11 bytes each and one
// allocation, where a hash map of strings costs a heap node and a copy of the name per entry.
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace mvl {

class NameIndex {
 public:
  static constexpr std::uint32_t kNone = UINT32_MAX;

  // Empties the index and sizes it for `count` names: the smallest power of two at most 0.7 full
  // (between 0.35 and 0.7 full), where "at most half full" took twice the room for a count just
  // past a power of two.
  void reset(std::size_t count) {
    std::size_t size = 16;
    while (10 * count > 7 * size) size *= 2;
    slots_.assign(size, kNone);
    mask_ = size - 1;
  }

  // Adds id under `name` (name_of(id) == name) and returns kNone, or, when the name is already
  // there, returns the id it has and adds nothing.
  template <class NameOf>
  std::uint32_t insert(std::uint32_t id, std::string_view name, const NameOf& name_of) {
    for (std::size_t s = hash(name) & mask_;; s = (s + 1) & mask_) {
      if (slots_[s] == kNone) {
        slots_[s] = id;
        return kNone;
      }
      if (name_of(slots_[s]) == name) return slots_[s];
    }
  }

  template <class NameOf>
  std::optional<std::uint32_t> find(std::string_view name, const NameOf& name_of) const {
    return find(name, hash(name), name_of);
  }

  // For lookups in bulk, a few names ahead of the comparisons: the hash of a name, the cache
  // line of its first slot, and the id in that slot (kNone when empty) whose name find() reads.
  static std::size_t hash(std::string_view name) { return std::hash<std::string_view>{}(name); }
  void prefetch(std::size_t hash) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[hash & mask_]);
  }
  std::uint32_t first(std::size_t hash) const {
    return slots_.empty() ? kNone : slots_[hash & mask_];
  }
  template <class NameOf>
  std::optional<std::uint32_t> find(std::string_view name, std::size_t hash,
                                    const NameOf& name_of) const {
    if (slots_.empty()) return std::nullopt;
    for (std::size_t s = hash & mask_;; s = (s + 1) & mask_) {
      if (slots_[s] == kNone) return std::nullopt;
      if (name_of(slots_[s]) == name) return slots_[s];
    }
  }

 private:
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

}  // namespace mvl
