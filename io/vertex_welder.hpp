// Numbers vertices so that bit-identical positions get one number: an open-addressing hash table
// with linear probing, cleared in O(1) between units by bumping a stamp, so it is allocated once
// and reused (node-based maps spent most of a mesh export in malloc).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "program/bit_cast.hpp"

namespace anygeo {

class VertexWelder {
 public:
  // Forgets every vertex.
  void clear() {
    if (++stamp_ == 0) {  // wrapped: old stamps could match again
      for (Entry& e : table_) e.stamp = 0;
      stamp_ = 1;
    }
    size_ = 0;
  }

  // The number of `p`: `next` if it is new (and then remembered), else the one it was given.
  std::uint32_t number(const std::array<float, 3>& p, std::uint32_t next, bool& inserted) {
    return number(p, hash(key_of(p)), next, inserted);
  }

  // A unit's table is megabytes, so a probe misses the cache. Callers with many corners hash
  // them all first with fetch(), which starts loading each one's slot, then number them with
  // the hashes: the loads overlap instead of each probe waiting for its own.
  std::size_t fetch(const std::array<float, 3>& p) const {
    const std::size_t h = hash(key_of(p));
    if (!table_.empty()) __builtin_prefetch(table_.data() + (h & (table_.size() - 1)));
    return h;
  }
  std::uint32_t number(const std::array<float, 3>& p, std::size_t hash, std::uint32_t next, bool& inserted) {
    if ((size_ + 1) * 2 > table_.size()) grow();
    const Key key = key_of(p);
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
      Entry& e = table_[i];
      if (e.stamp != stamp_) {
        e = Entry{key, stamp_, next};
        ++size_;
        inserted = true;
        return next;
      }
      if (e.key[0] == key[0] && e.key[1] == key[1] && e.key[2] == key[2]) {
        inserted = false;
        return e.number;
      }
    }
  }

 private:
  using Key = std::array<std::uint32_t, 3>;
  static Key key_of(const std::array<float, 3>& p) {
    return {bit_cast<std::uint32_t>(p[0]), bit_cast<std::uint32_t>(p[1]), bit_cast<std::uint32_t>(p[2])};
  }
  struct Entry {
    Key key;
    std::uint32_t stamp = 0;
    std::uint32_t number = 0;
  };
  static std::size_t hash(const Key& k) {
    std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + k[1] * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + k[2] * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  void grow() {
    std::vector<Entry> old = std::move(table_);
    table_.assign(old.empty() ? 1024 : old.size() * 2, Entry{});
    const std::uint32_t live = stamp_;
    stamp_ = 1;
    size_ = 0;
    const std::size_t mask = table_.size() - 1;
    for (const Entry& e : old) {
      if (e.stamp != live) continue;
      std::size_t i = hash(e.key) & mask;
      while (table_[i].stamp == stamp_) i = (i + 1) & mask;
      table_[i] = Entry{e.key, stamp_, e.number};
      ++size_;
    }
  }

  std::vector<Entry> table_;
  std::uint32_t stamp_ = 1;
  std::size_t size_ = 0;
};

}  // namespace anygeo
