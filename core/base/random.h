#pragma once

#include <cstdint>

namespace ego {

// The splitmix64 finaliser (Steele et al. 2014): a fixed, portable hash of a
// 64-bit value. Used as a stateless generator where results must not depend
// on the platform's distributions or on the order of evaluation (threads).
constexpr uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace ego
