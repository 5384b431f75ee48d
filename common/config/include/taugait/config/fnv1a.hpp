// FNV-1a, 64 bits: the one hash behind taugait's file checksums, config hashes, set-up
// fingerprints and state hashes (not cryptographic). The standard parameters (offset basis
// 14695981039346656037, prime 1099511628211), so any FNV-1a tool reproduces a value:
// `fnv1a64("a")` is 0xaf63dc4c8601ec8c.
//
// Files written before this hash was standard carry values of the same loop started from a
// mistyped basis, 1469598103934665603: kLegacyBasis. Each file format says which one it holds
// (see checksum_line, setup_fingerprint's "fp3", study.yaml's "fnv1a64:"), so those files still
// read and check.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace taugait::config {

inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;
inline constexpr std::uint64_t kLegacyBasis = 1469598103934665603ull;
inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ull;

// Feeds bytes into a running hash `h` (start it at the basis): for hashes built piece by piece.
constexpr std::uint64_t fnv1a64_add(std::uint64_t h, std::span<const unsigned char> bytes) {
  for (const unsigned char b : bytes) h = (h ^ b) * kFnv1aPrime;
  return h;
}

constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t basis = kFnv1aBasis) {
  std::uint64_t h = basis;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * kFnv1aPrime;
  return h;
}

static_assert(fnv1a64("") == kFnv1aBasis);
static_assert(fnv1a64("a") == 0xaf63dc4c8601ec8cull);  // the FNV reference test vector
static_assert(fnv1a64("foobar") == 0x85944171f73967e8ull);

}  // namespace taugait::config
