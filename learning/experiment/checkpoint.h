#pragma once
// Resume snapshots (docs/model.md §7). The datasets are appended to a log, one record
// per iteration, from which every model's data and every goal store is
// rebuilt; the snapshot holds only what the log cannot rebuild (the random
// state with the normal distribution's spare draw, the interests, the
// SAGG-RIAC tree, the interest rows) plus the log's length and hash, so
// that it stays small. Layout under the run folder:
//   .checkpoint/datasets.log   records, appended and flushed before a snapshot
//   .checkpoint/state.bin      the snapshot, written to a temporary and renamed
// The snapshot also holds the profile file's values (core/toml_canonical.h):
// the configuration names the profile, and an edited profile must not
// resume silently. A snapshot whose checksum, configuration, profile values
// or log prefix does not match is refused with a message naming what is
// wrong.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "core/fingerprint.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {

// One record of the log; `read_record` returns false at a clean end and
// throws core::InputError on a truncated or malformed record.
void encode_record(const IterationRecord& r, std::string& out);
bool decode_record(const char*& at, const char* end, IterationRecord& r);

class Checkpoint {
 public:
  explicit Checkpoint(std::filesystem::path run_dir);
  ~Checkpoint();
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  static std::filesystem::path folder(const std::filesystem::path& run_dir);
  bool has_snapshot() const;

  // A fresh log (any old one is discarded).
  void start();
  // Rebuilds `trial` from the snapshot and the log, then keeps appending.
  // Throws core::InputError if they are corrupt or belong to another
  // configuration.
  void resume(Trial& trial);
  void append(const IterationRecord& r);
  void snapshot(const Trial& trial);
  // Streams the log's records (the sample log is made from it).
  void for_each_record(const std::function<void(const IterationRecord&)>& f) const;
  void remove();

  std::uint64_t log_bytes() const { return log_bytes_; }

 private:
  std::filesystem::path dir_;
  std::FILE* log_ = nullptr;
  std::uint64_t log_bytes_ = 0;
  std::uint64_t log_hash_;
  std::string buffer_;
};

// Every value of the profile file the trial reads, in a canonical text
// (core/toml_canonical.h): the configuration names the profile, this says
// what it held. The snapshot records it; a finished run, its fnv1a.
std::string profile_values(const Trial& trial);

// FNV-1a and the fingerprints a run records (of its profile's values, of
// its condition): core/fingerprint.h.
using core::fingerprint;
using core::fnv1a;

// The dataset log's hash (checkpoint format 3), continued from `h`: FNV-1a's
// step on 8-byte words, each followed by a shift that carries its high bits
// down (a product carries only up), then fnv1a() on the bytes left. A
// record of 600 bytes costs 75 dependent multiplications, not 600. Every
// step is a bijection of h, so any one changed word changes the hash.
inline constexpr std::uint64_t kLogHashStart = 1469598103934665603ull;
std::uint64_t log_hash(const void* data, std::size_t n, std::uint64_t h);

}  // namespace tooluse::learning
