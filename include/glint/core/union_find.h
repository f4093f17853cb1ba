// glint/core/union_find.h -- disjoint sets over the indices 0 .. n-1 (clusters of ridge
// candidates, regions of overlapping projectors).
//
// Conventions
//  - Deterministic: the representative of a set is its smallest index, whatever the order
//    of the unions, so a caller may use find() as a key that does not depend on that order.
//  - find() halves paths; no ranks (the sets here are small, and the smallest-index root is
//    worth more than the balance).
#pragma once

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace glint {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : root_(n) { std::iota(root_.begin(), root_.end(), size_t{0}); }

  size_t size() const { return root_.size(); }

  // The representative (smallest index) of i's set. i < size().
  size_t find(size_t i) {
    while (root_[i] != i) i = root_[i] = root_[root_[i]];
    return i;
  }

  // Joins the sets of a and b; returns false when they were one set already.
  bool unite(size_t a, size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    if (b < a) std::swap(a, b);
    root_[b] = a;
    return true;
  }

 private:
  std::vector<size_t> root_;
};

}  // namespace glint
