// The visited store of the D-graph search (5.2): the set of (reduced) D-node tuples seen so far,
// each with the id of its D-node. A tuple has one entry per pair of parts, a floorgraph cell
// index or -1 for an eliminated entry (the dissertation's '*'), so tuples have a fixed length and
// entry q lies in [-1, cells[q]).
//
// Two representations behind one class, selected by QueryOptions::visited:
// - kHash: every tuple packed into a fixed number of bytes per entry (1, 2 or 4: the fewest that
//   hold the largest floorgraph), the packed tuples back to back in one arena, and an open
//   addressing table (linear probing) of their indices; lookups hash the packed bytes.
// - kTrie: the trie of Fig. 5.2a. Tuples are paths from the root, one level per entry; the
//   children of a trie node are kept sorted by entry (binary search: O(D log m) per operation
//   for D entries and at most m children, as in 5.2), and a path's unique suffix is stored
//   packed at its leaf, pushed down one level at a time when another tuple shares it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tsep/query.hpp"

namespace tsep::detail {

class VisitedTuples {
 public:
  // cells[q]: the number of cells of entry q's floorgraph.
  VisitedTuples(VisitedStore kind, const std::vector<int>& cells);

  // The id stored with t, or -1.
  int find(const std::vector<int>& t) const;
  // kTrie only: the id of a stored tuple that covers t (every entry of it is -1 or equal to t's,
  // and -1 where t's is: its cell contains t's cell), or -1 when none is found within `budget`
  // trie steps (decremented; a miss proves nothing then).
  int find_covering(const std::vector<int>& t, long& budget) const;
  // Stores t with id unless t is stored already; returns the id stored with t.
  int insert(const std::vector<int>& t, int id);

  std::size_t size() const { return count_; }
  // Heap bytes held by the store (capacities of its arrays).
  std::size_t bytes() const;

 private:
  // Packed entries: entry value + 1 in width_ bytes, little endian.
  void pack(const std::vector<int>& t, std::size_t from, std::vector<std::uint8_t>& out) const;
  std::uint32_t unpacked(const std::uint8_t* at, std::size_t i) const;
  bool suffix_equal(const std::uint8_t* at, const std::vector<int>& t, std::size_t from) const;

  // kHash
  std::uint64_t hash(const std::uint8_t* key) const;
  std::size_t slot_of(const std::uint8_t* key) const;  // the slot holding key, or the empty one
  void grow();

  // kTrie: an edge is labelled with entry value + 1; target >= 0 is a trie node, < 0 the leaf
  // ~target. A node's edges are edges_[begin, begin + size), sorted by label, in a block of
  // capacity bit_ceil(size) (blocks freed on growth are reused by size class).
  struct Edge {
    std::uint32_t label;
    std::int32_t target;
  };
  struct TrieNode {
    std::uint32_t begin = 0, size = 0;
  };
  struct Leaf {
    std::uint32_t suffix;  // offset in suffixes_ of the entries below the leaf's edge
    std::int32_t id;
  };
  // The edge of `node` labelled `label`, or nullptr.
  const Edge* edge(const TrieNode& node, std::uint32_t label) const;
  // Inserts an edge into node n (label not present); returns its index in edges_.
  std::uint32_t add_edge(std::uint32_t n, std::uint32_t label, std::int32_t target);
  std::int32_t new_leaf(const std::vector<int>& t, std::size_t from, int id);
  int trie_insert(const std::vector<int>& t, int id);

  VisitedStore kind_;
  std::size_t length_ = 0;  // entries per tuple
  std::size_t width_ = 1;   // bytes per packed entry
  std::size_t count_ = 0;   // tuples stored
  int empty_id_ = -1;       // length 0: the one tuple's id

  // kHash
  std::vector<std::uint8_t> keys_;    // packed tuples, length_ * width_ bytes each
  std::vector<std::int32_t> ids_;     // the id of each packed tuple
  std::vector<std::uint32_t> slots_;  // index + 1 of a packed tuple, 0 = empty; size a power of 2

  // kTrie
  std::vector<TrieNode> nodes_;  // nodes_[0]: the root (entry 0)
  std::vector<Edge> edges_;
  std::vector<std::vector<std::uint32_t>> free_blocks_;  // by log2 of the capacity
  std::vector<Leaf> leaves_;
  std::vector<std::uint8_t> suffixes_;
  mutable std::vector<std::uint8_t> scratch_;  // the packed tuple of the current operation
};

}  // namespace tsep::detail
