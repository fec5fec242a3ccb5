#pragma once
// A set of names by 32-bit id, the names kept by the caller: one flat open-addressing table of ids
// (linear probing, 0.7 full), so indexing a million names costs about 6 bytes each and one
// allocation, where a hash map of strings costs a heap node and a copy of the name per entry.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/huge_pages.hpp"

namespace mvl {

class NameIndex {
 public:
  static constexpr std::uint32_t kNone = UINT32_MAX;

  // Empties the index and sizes it for `count` names, ids below count: 0.7 full at count (a power
  // of two took up to twice the room: 10.5 bytes a name for the 106,393 of a generated netlist of
  // 10^5 gates, where 0.7 is 6.1).
  void reset(std::size_t count) {
    // At least one slot stays empty (count < 2^32 - 1: the ids are 32-bit, kNone is none).
    size_ = std::min<std::size_t>(std::max<std::size_t>(16, (10 * count + 6) / 7), UINT32_MAX);
    std::vector<std::uint32_t>().swap(slots_);
    reserve_huge(slots_, size_);  // every access is random: the TLB misses of 4 kB pages
    slots_.assign(size_, kNone);
    // The bits above the ids' hold some bits of the name's hash, so that a probe passes over
    // most other names without reading them (each a cache miss in a big network: the .bench
    // load of 10^7 gates spent a sixth of its time comparing names). The largest entry, all
    // ones, is no id's (ids are below count).
    const int id_bits = std::bit_width(count);
    id_mask_ = id_bits >= 32 ? UINT32_MAX : (std::uint32_t{1} << id_bits) - 1;
  }

  // Adds id under `name` (name_of(id) == name) and returns kNone, or, when the name is already
  // there, returns the id it has and adds nothing.
  template <class NameOf>
  std::uint32_t insert(std::uint32_t id, std::string_view name, const NameOf& name_of) {
    const std::size_t h = hash(name);
    const std::uint32_t t = tag(h);
    for (std::size_t s = slot(h);; s = next(s)) {
      const std::uint32_t e = slots_[s];
      if (e == kNone) {
        slots_[s] = t | id;
        return kNone;
      }
      if ((e & ~id_mask_) == t && name_of(e & id_mask_) == name) return e & id_mask_;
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
    if (!slots_.empty()) __builtin_prefetch(&slots_[slot(hash)]);
  }
  std::uint32_t first(std::size_t hash) const {
    if (slots_.empty()) return kNone;
    const std::uint32_t e = slots_[slot(hash)];
    return e == kNone ? kNone : e & id_mask_;
  }
  template <class NameOf>
  std::optional<std::uint32_t> find(std::string_view name, std::size_t hash,
                                    const NameOf& name_of) const {
    if (slots_.empty()) return std::nullopt;
    const std::uint32_t t = tag(hash);
    for (std::size_t s = slot(hash);; s = next(s)) {
      const std::uint32_t e = slots_[s];
      if (e == kNone) return std::nullopt;
      if ((e & ~id_mask_) == t && name_of(e & id_mask_) == name) return e & id_mask_;
    }
  }

 private:
  // A name's first slot, from the hash's low 32 bits (size_ < 2^32), without a division.
  std::size_t slot(std::size_t hash) const {
    return static_cast<std::size_t>((hash & UINT32_MAX) * size_ >> 32);
  }
  std::size_t next(std::size_t s) const { return s + 1 == size_ ? 0 : s + 1; }
  // The hash's top bits, where an entry keeps them.
  std::uint32_t tag(std::size_t hash) const {
    return static_cast<std::uint32_t>(hash >> 32) & ~id_mask_;
  }

  std::vector<std::uint32_t> slots_;  // tag | id, kNone when empty
  std::size_t size_ = 0;
  std::uint32_t id_mask_ = UINT32_MAX;
};

}  // namespace mvl
