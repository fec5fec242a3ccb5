#pragma once
// Compressed sparse rows from a list of pairs: the items of key k are
// items[begin[k] .. begin[k + 1]), in the order of the pairs (a counting sort by key).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mvl {

template <class Pair, class KeyOf, class ItemOf>
void build_csr(std::size_t keys, const std::vector<Pair>& pairs, const KeyOf& key_of,
               const ItemOf& item_of, std::vector<std::uint32_t>& begin,
               std::vector<std::uint32_t>& items) {
  begin.assign(keys + 1, 0);
  for (const Pair& p : pairs) ++begin[key_of(p) + 1];
  for (std::size_t k = 0; k < keys; ++k) begin[k + 1] += begin[k];
  items.resize(begin[keys]);
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const Pair& p : pairs) items[fill[key_of(p)]++] = item_of(p);
}

}  // namespace mvl
