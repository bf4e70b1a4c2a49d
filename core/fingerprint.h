#pragma once
// FNV-1a, 64 bits, and the fingerprints made of it ("fnv1a64:<16 hex
// digits>"): what a run records of its profile's values and its condition,
// and a goal set of its points. Not a cryptographic hash: a way to tell
// two texts apart that is the same on every machine.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tooluse::core {

// FNV-1a continued from `h`.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull);
// "fnv1a64:<16 hex digits>" of a text.
std::string fingerprint(std::string_view text);

}  // namespace tooluse::core
