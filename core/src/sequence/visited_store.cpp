// The visited store of the D-graph search (5.2): packed tuples in a hash table, or a trie.
#include "sequence/visited_store.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "tsep/error.hpp"

namespace tsep::detail {

VisitedTuples::VisitedTuples(VisitedStore kind, const std::vector<int>& cells)
    : kind_(kind), length_(cells.size()) {
  // Entries are stored as value + 1 in [0, cells[q]]: the fewest bytes that hold the largest.
  const int largest = cells.empty() ? 0 : *std::max_element(cells.begin(), cells.end());
  width_ = largest < (1 << 8) ? 1 : largest < (1 << 16) ? 2 : 4;
  if (kind_ == VisitedStore::kHash) {
    slots_.assign(1024, 0);
  } else {
    nodes_.emplace_back();
  }
}

void VisitedTuples::pack(const std::vector<int>& t, std::size_t from,
                         std::vector<std::uint8_t>& out) const {
  for (std::size_t q = from; q < length_; ++q) {
    const auto v = static_cast<std::uint32_t>(t[q] + 1);
    for (std::size_t b = 0; b < width_; ++b) out.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
  }
}

std::uint32_t VisitedTuples::unpacked(const std::uint8_t* at, std::size_t i) const {
  std::uint32_t v = 0;
  for (std::size_t b = 0; b < width_; ++b)
    v |= static_cast<std::uint32_t>(at[i * width_ + b]) << (8 * b);
  return v;
}

bool VisitedTuples::suffix_equal(const std::uint8_t* at, const std::vector<int>& t,
                                 std::size_t from) const {
  for (std::size_t q = from; q < length_; ++q) {
    if (unpacked(at, q - from) != static_cast<std::uint32_t>(t[q] + 1)) return false;
  }
  return true;
}

int VisitedTuples::find(const std::vector<int>& t) const {
  if (t.size() != length_) throw InternalError("visited store: a tuple of the wrong length");
  if (length_ == 0) return empty_id_;
  if (kind_ == VisitedStore::kHash) {
    scratch_.clear();
    pack(t, 0, scratch_);
    const std::uint32_t s = slots_[slot_of(scratch_.data())];
    return s == 0 ? -1 : ids_[s - 1];
  }
  std::uint32_t n = 0;
  for (std::size_t d = 0; d < length_; ++d) {
    const Edge* e = edge(nodes_[n], static_cast<std::uint32_t>(t[d] + 1));
    if (e == nullptr) return -1;
    if (e->target >= 0) {
      n = static_cast<std::uint32_t>(e->target);
      continue;
    }
    const Leaf& leaf = leaves_[~e->target];
    return suffix_equal(suffixes_.data() + leaf.suffix, t, d + 1) ? leaf.id : -1;
  }
  throw InternalError("visited store: a trie path without a leaf");
}

int VisitedTuples::find_covering(const std::vector<int>& t, long& budget) const {
  if (kind_ != VisitedStore::kTrie) throw InternalError("visited store: covering needs the trie");
  if (t.size() != length_) throw InternalError("visited store: a tuple of the wrong length");
  if (length_ == 0) return empty_id_;
  // Depth first over the trie, following at depth d the edge of t's entry and the wildcard's.
  std::vector<std::pair<std::uint32_t, std::size_t>> stack{{0, 0}};
  while (!stack.empty()) {
    if (--budget < 0) return -1;
    const auto [n, d] = stack.back();
    stack.pop_back();
    const auto own = static_cast<std::uint32_t>(t[d] + 1);
    // t's own entry first, then the wildcard (once, when t's entry is the wildcard itself).
    for (std::uint32_t label : {own, 0u}) {
      const Edge* e = edge(nodes_[n], label);
      if (e != nullptr) {
        if (e->target >= 0) {
          stack.emplace_back(static_cast<std::uint32_t>(e->target), d + 1);
        } else {
          const Leaf& leaf = leaves_[~e->target];
          const std::uint8_t* at = suffixes_.data() + leaf.suffix;
          bool covers = true;
          for (std::size_t q = d + 1; q < length_ && covers; ++q) {
            const std::uint32_t v = unpacked(at, q - d - 1);
            covers = v == 0 || v == static_cast<std::uint32_t>(t[q] + 1);
          }
          if (covers) return leaf.id;
        }
      }
      if (own == 0) break;
    }
  }
  return -1;
}

int VisitedTuples::insert(const std::vector<int>& t, int id) {
  if (t.size() != length_) throw InternalError("visited store: a tuple of the wrong length");
  if (length_ == 0) {
    if (empty_id_ < 0) {
      empty_id_ = id;
      ++count_;
    }
    return empty_id_;
  }
  if (kind_ == VisitedStore::kTrie) return trie_insert(t, id);
  scratch_.clear();
  pack(t, 0, scratch_);
  std::size_t s = slot_of(scratch_.data());
  if (slots_[s] != 0) return ids_[slots_[s] - 1];
  // Load factor at most 1/2: linear probing then needs about 1.5 probes per hit, 2.5 per miss.
  if (2 * (count_ + 1) > slots_.size()) {
    grow();
    s = slot_of(scratch_.data());
  }
  keys_.insert(keys_.end(), scratch_.begin(), scratch_.end());
  ids_.push_back(id);
  ++count_;
  slots_[s] = static_cast<std::uint32_t>(count_);
  return id;
}

// 64-bit words of the packed key, multiplied and folded, then the splitmix64 finaliser.
std::uint64_t VisitedTuples::hash(const std::uint8_t* key) const {
  const std::size_t n = length_ * width_;
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ n;
  for (std::size_t at = 0; at < n; at += 8) {
    std::uint64_t w = 0;
    std::memcpy(&w, key + at, std::min<std::size_t>(8, n - at));
    h = (h ^ w) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
  }
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

std::size_t VisitedTuples::slot_of(const std::uint8_t* key) const {
  const std::size_t n = length_ * width_;
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
    const std::uint32_t s = slots_[i];
    if (s == 0 || std::memcmp(keys_.data() + (s - 1) * n, key, n) == 0) return i;
  }
}

void VisitedTuples::grow() {
  const std::size_t n = length_ * width_;
  std::vector<std::uint32_t> old(slots_.size() * 2, 0);
  slots_.swap(old);
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t s : old) {
    if (s == 0) continue;
    std::size_t i = hash(keys_.data() + (s - 1) * n) & mask;
    while (slots_[i] != 0) i = (i + 1) & mask;
    slots_[i] = s;
  }
}

const VisitedTuples::Edge* VisitedTuples::edge(const TrieNode& node, std::uint32_t label) const {
  const Edge* first = edges_.data() + node.begin;
  const Edge* last = first + node.size;
  const Edge* e = std::lower_bound(first, last, label,
                                   [](const Edge& x, std::uint32_t l) { return x.label < l; });
  return e != last && e->label == label ? e : nullptr;
}

std::uint32_t VisitedTuples::add_edge(std::uint32_t n, std::uint32_t label, std::int32_t target) {
  const std::uint32_t size = nodes_[n].size;
  const std::uint32_t cap = size == 0 ? 0 : std::bit_ceil(size);
  if (size == cap) {
    // A full block: move the edges to a block of twice the capacity, reusing a freed one.
    const std::uint32_t grown = cap == 0 ? 1 : 2 * cap;
    const auto cls = static_cast<std::size_t>(std::countr_zero(grown));
    if (free_blocks_.size() <= cls) free_blocks_.resize(cls + 1);
    std::uint32_t begin;
    if (!free_blocks_[cls].empty()) {
      begin = free_blocks_[cls].back();
      free_blocks_[cls].pop_back();
    } else {
      begin = static_cast<std::uint32_t>(edges_.size());
      edges_.resize(edges_.size() + grown);
    }
    const std::uint32_t old = nodes_[n].begin;
    std::copy(edges_.begin() + old, edges_.begin() + old + size, edges_.begin() + begin);
    if (cap > 0) free_blocks_[static_cast<std::size_t>(std::countr_zero(cap))].push_back(old);
    nodes_[n].begin = begin;
  }
  const std::uint32_t begin = nodes_[n].begin;
  Edge* first = edges_.data() + begin;
  Edge* at = std::lower_bound(first, first + size, label,
                              [](const Edge& x, std::uint32_t l) { return x.label < l; });
  std::copy_backward(at, first + size, first + size + 1);
  *at = {label, target};
  ++nodes_[n].size;
  return begin + static_cast<std::uint32_t>(at - first);
}

std::int32_t VisitedTuples::new_leaf(const std::vector<int>& t, std::size_t from, int id) {
  leaves_.push_back({static_cast<std::uint32_t>(suffixes_.size()), id});
  pack(t, from, suffixes_);
  ++count_;
  return ~static_cast<std::int32_t>(leaves_.size() - 1);
}

int VisitedTuples::trie_insert(const std::vector<int>& t, int id) {
  std::uint32_t n = 0;
  for (std::size_t d = 0; d < length_; ++d) {
    const auto label = static_cast<std::uint32_t>(t[d] + 1);
    const Edge* e = edge(nodes_[n], label);
    if (e == nullptr) {
      add_edge(n, label, new_leaf(t, d + 1, id));
      return id;
    }
    if (e->target >= 0) {
      n = static_cast<std::uint32_t>(e->target);
      continue;
    }
    // A leaf: its suffix holds entries d + 1 ... length - 1 of a stored tuple.
    const std::int32_t leaf = ~e->target;
    const std::uint8_t* s = suffixes_.data() + leaves_[leaf].suffix;
    std::size_t k = d + 1;
    while (k < length_ && unpacked(s, k - d - 1) == static_cast<std::uint32_t>(t[k] + 1)) ++k;
    if (k == length_) return leaves_[leaf].id;
    // Push the shared part d + 1 ... k - 1 down into a chain of trie nodes; the node at depth k
    // branches into the old leaf (its suffix now starting at k + 1) and the new one.
    const std::uint32_t old_label = unpacked(s, k - d - 1);
    auto edge_index = static_cast<std::uint32_t>(e - edges_.data());
    for (std::size_t depth = d + 1; depth <= k; ++depth) {
      const auto m = static_cast<std::uint32_t>(nodes_.size());
      nodes_.emplace_back();
      edges_[edge_index].target = static_cast<std::int32_t>(m);
      if (depth < k) {
        edge_index = add_edge(m, static_cast<std::uint32_t>(t[depth] + 1), ~leaf);
      } else {
        leaves_[leaf].suffix += static_cast<std::uint32_t>((k - d) * width_);
        add_edge(m, old_label, ~leaf);
        add_edge(m, static_cast<std::uint32_t>(t[k] + 1), new_leaf(t, k + 1, id));
      }
    }
    return id;
  }
  throw InternalError("visited store: a trie path without a leaf");
}

std::size_t VisitedTuples::bytes() const {
  std::size_t b = keys_.capacity() + ids_.capacity() * sizeof(std::int32_t) +
                  slots_.capacity() * sizeof(std::uint32_t) + nodes_.capacity() * sizeof(TrieNode) +
                  edges_.capacity() * sizeof(Edge) + leaves_.capacity() * sizeof(Leaf) +
                  suffixes_.capacity() + scratch_.capacity() +
                  free_blocks_.capacity() * sizeof(std::vector<std::uint32_t>);
  for (const auto& f : free_blocks_) b += f.capacity() * sizeof(std::uint32_t);
  return b;
}

}  // namespace tsep::detail
