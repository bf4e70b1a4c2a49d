#include "learning/experiment/checkpoint.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/toml_canonical.h"

namespace tooluse::learning {

namespace fs = std::filesystem;

namespace {

// Format 2 added the profile's values (format 1 named the profile only, so
// an edited profile resumed silently). Format 3 hashes the dataset log a
// word at a time (log_hash()) where format 2 hashed it a byte at a time
// (fnv1a()), a dependent multiplication per byte that cost 2-3 % of a
// trial. A format-2 snapshot still resumes: its log is checked with
// fnv1a() while it is hashed anew, and the run goes on in format 3.
constexpr char kMagic[] = "tooluse-checkpoint-3";
constexpr char kMagicFormat2[] = "tooluse-checkpoint-2";
constexpr char kMagicFormat1[] = "tooluse-checkpoint-1";
static_assert(sizeof kMagic == sizeof kMagicFormat2 && sizeof kMagic == sizeof kMagicFormat1);

void put_text(std::ostream& out, const std::string& text) {
  const std::uint64_t size = text.size();
  out.write(reinterpret_cast<const char*>(&size), sizeof size);
  out << text;
}
std::string get_text(std::istream& in, std::uint64_t limit, const std::string& where) {
  std::uint64_t size = 0;
  in.read(reinterpret_cast<char*>(&size), sizeof size);
  if (!in || size > limit) throw core::InputError(where + " is corrupt");
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (!in) throw core::InputError(where + " is corrupt");
  return text;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_doubles(std::string& out, const std::vector<double>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}
template <class T>
void get(const char*& at, const char* end, T& v) {
  if (end - at < static_cast<std::ptrdiff_t>(sizeof v)) {
    throw core::InputError("checkpoint: the dataset log is truncated");
  }
  std::memcpy(&v, at, sizeof v);
  at += sizeof v;
}
void get_doubles(const char*& at, const char* end, std::vector<double>& v, std::size_t n) {
  v.resize(n);
  if (end - at < static_cast<std::ptrdiff_t>(n * sizeof(double))) {
    throw core::InputError("checkpoint: the dataset log is truncated");
  }
  if (n > 0) std::memcpy(v.data(), at, n * sizeof(double));  // an empty vector's data() may be null
  at += n * sizeof(double);
}

std::string read_whole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw core::InputError("checkpoint: cannot read '" + p.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string profile_values(const Trial& trial) {
  return core::canonical_toml(*trial.environment().profile().document);
}


std::uint64_t log_hash(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (; n >= 8; n -= 8, p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
    h = (h ^ w) * 1099511628211ull;
    h ^= h >> 32;
  }
  return fnv1a(p, n, h);
}

void encode_record(const IterationRecord& r, std::string& out) {
  out.clear();
  const Production& p = r.production;
  put(out, std::uint8_t(r.bootstrap));
  put(out, r.iteration);
  put(out, std::int8_t(p.babbling));
  put(out, std::int8_t(p.choice));
  put(out, std::uint8_t(p.motor.size()));
  put(out, std::uint8_t(r.sensory.size()));
  put(out, std::uint8_t(p.goal.size()));
  put(out, std::uint8_t(p.choice_point.size()));
  put_doubles(out, p.motor);
  put_doubles(out, r.sensory);
  put_doubles(out, p.goal);
  put_doubles(out, p.choice_point);
  const sim::FinalState& f = r.final;
  const double fin[8] = {f.hand.x,          f.hand.y,          f.stick_ends[0].x, f.stick_ends[0].y,
                         f.stick_ends[1].x, f.stick_ends[1].y, f.sphere.x,        f.sphere.y};
  out.append(reinterpret_cast<const char*>(fin), sizeof fin);
  put(out, std::int32_t(f.held));
  put(out, std::int32_t(f.box));
}

bool decode_record(const char*& at, const char* end, IterationRecord& r) {
  if (at == end) return false;
  std::uint8_t boot, nm, ns, ng, nt;
  std::int8_t babbling, choice;
  get(at, end, boot);
  get(at, end, r.iteration);
  get(at, end, babbling);
  get(at, end, choice);
  get(at, end, nm);
  get(at, end, ns);
  get(at, end, ng);
  get(at, end, nt);
  r.bootstrap = boot != 0;
  Production& p = r.production;
  p.babbling = babbling;
  p.choice = choice;
  get_doubles(at, end, p.motor, nm);
  get_doubles(at, end, r.sensory, ns);
  get_doubles(at, end, p.goal, ng);
  get_doubles(at, end, p.choice_point, nt);
  std::vector<double> fin;
  get_doubles(at, end, fin, 8);
  r.final.hand = {fin[0], fin[1]};
  r.final.stick_ends[0] = {fin[2], fin[3]};
  r.final.stick_ends[1] = {fin[4], fin[5]};
  r.final.sphere = {fin[6], fin[7]};
  std::int32_t held, box;
  get(at, end, held);
  get(at, end, box);
  r.final.held = held;
  r.final.box = box;
  return true;
}

Checkpoint::Checkpoint(fs::path run_dir) : dir_(folder(run_dir)), log_hash_(kLogHashStart) {}

Checkpoint::~Checkpoint() {
  if (log_) std::fclose(log_);
}

fs::path Checkpoint::folder(const fs::path& run_dir) { return run_dir / ".checkpoint"; }

bool Checkpoint::has_snapshot() const { return fs::exists(dir_ / "state.bin"); }

void Checkpoint::start() {
  fs::create_directories(dir_);
  if (log_) std::fclose(log_);
  fs::remove(dir_ / "state.bin");
  log_ = std::fopen((dir_ / "datasets.log").c_str(), "wb");
  if (!log_) {
    throw core::InputError("cannot write '" + (dir_ / "datasets.log").string() +
                           "': " + std::strerror(errno));
  }
  log_bytes_ = 0;
  log_hash_ = kLogHashStart;
}

void Checkpoint::append(const IterationRecord& r) {
  encode_record(r, buffer_);
  const std::uint32_t n = static_cast<std::uint32_t>(buffer_.size());
  // A length prefix lets the reader step over records without decoding.
  if (std::fwrite(&n, sizeof n, 1, log_) != 1 ||
      std::fwrite(buffer_.data(), 1, buffer_.size(), log_) != buffer_.size()) {
    throw core::InputError("cannot append to the dataset log '" +
                           (dir_ / "datasets.log").string() + "': " + std::strerror(errno));
  }
  log_hash_ = log_hash(&n, sizeof n, log_hash_);
  log_hash_ = log_hash(buffer_.data(), buffer_.size(), log_hash_);
  log_bytes_ += sizeof n + buffer_.size();
}

void Checkpoint::snapshot(const Trial& trial) {
  // The log reaches the kernel before the snapshot that counts on it: a
  // killed process loses neither (the page cache outlives it).
  if (std::fflush(log_) != 0) {
    throw core::InputError("cannot write the dataset log '" + (dir_ / "datasets.log").string() +
                           "': " + std::strerror(errno));
  }
  // The file is put together in the stream's own buffer: magic, the
  // payload's size (written once the payload is), payload, checksum. A
  // state is megabytes, written every --checkpoint-every iterations, so
  // it is not copied from buffer to buffer.
  std::ostringstream body;
  const std::uint64_t unknown = 0;
  body.write(kMagic, sizeof kMagic);
  body.write(reinterpret_cast<const char*>(&unknown), sizeof unknown);
  put_text(body, trial.resolved_json().dump());
  put_text(body, profile_values(trial));
  body.write(reinterpret_cast<const char*>(&log_bytes_), sizeof log_bytes_);
  body.write(reinterpret_cast<const char*>(&log_hash_), sizeof log_hash_);
  trial.save_state(body);
  std::string file = std::move(body).str();
  const std::size_t head = sizeof kMagic + sizeof(std::uint64_t);
  const std::uint64_t size = file.size() - head;
  std::memcpy(file.data() + sizeof kMagic, &size, sizeof size);
  const std::uint64_t sum = fnv1a(file.data() + head, size);
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  core::write_file_atomically(dir_ / "state.bin", file);
}

void Checkpoint::resume(Trial& trial) {
  const fs::path state = dir_ / "state.bin";
  const std::string file = read_whole(state);
  const std::string where = "checkpoint '" + state.string() + "'";
  const std::size_t head = sizeof kMagic + sizeof(std::uint64_t);
  if (file.size() >= sizeof kMagicFormat1 &&
      std::memcmp(file.data(), kMagicFormat1, sizeof kMagicFormat1) == 0) {
    throw core::InputError(where + " was written by an earlier tooluse (checkpoint format 1, "
                           "which does not record the profile's values, so this version "
                           "cannot check them); finish the run with the version that started "
                           "it, or remove the folder to start over");
  }
  const bool format2 =
      file.size() >= head && std::memcmp(file.data(), kMagicFormat2, sizeof kMagicFormat2) == 0;
  if (file.size() < head ||
      (!format2 && std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)) {
    throw core::InputError(where + " is not a tooluse checkpoint (or is truncated); "
                           "remove the folder to start over");
  }
  std::uint64_t size = 0;
  std::memcpy(&size, file.data() + sizeof kMagic, sizeof size);
  if (file.size() != head + size + sizeof(std::uint64_t)) {
    throw core::InputError(where + " is truncated or corrupt; remove the folder to start over");
  }
  const char* payload = file.data() + head;
  std::uint64_t sum = 0;
  std::memcpy(&sum, payload + size, sizeof sum);
  if (sum != fnv1a(payload, size)) {
    throw core::InputError(where + " is corrupt (checksum mismatch); remove the folder to start "
                           "over");
  }
  std::istringstream body(std::string(payload, size));
  const std::string config = get_text(body, size, where);
  if (config != trial.resolved_json().dump()) {
    throw core::InputError(where + " belongs to another configuration: " + config +
                           "; this run is " + trial.resolved_json().dump());
  }
  const std::string values = get_text(body, size, where);
  const std::string now = profile_values(trial);
  if (values != now) {
    std::vector<std::string> changed = core::canonical_differences(values, now);
    if (changed.empty()) changed.push_back("its values");
    const sim::Profile& profile = trial.environment().profile();
    std::string list;
    for (std::size_t k = 0; k < changed.size() && k < 8; ++k) list += (k ? "; " : "") + changed[k];
    if (changed.size() > 8) list += "; and " + std::to_string(changed.size() - 8) + " more";
    throw core::InputError("cannot resume from " + where + ": the profile '" + profile.name +
                           "' (" + profile.source + ") differs from the one the run started "
                           "with: " + list + "; restore it, or start the run over in a new "
                           "folder");
  }
  std::uint64_t log_bytes = 0, recorded_hash = 0;
  body.read(reinterpret_cast<char*>(&log_bytes), sizeof log_bytes);
  body.read(reinterpret_cast<char*>(&recorded_hash), sizeof recorded_hash);
  if (!body) throw core::InputError(where + " is corrupt");

  // Replay the log's prefix that the snapshot counts on; anything after it
  // was written after the snapshot and is discarded.
  const fs::path log_path = dir_ / "datasets.log";
  std::error_code ec;
  const std::uintmax_t on_disk = fs::file_size(log_path, ec);
  if (ec || on_disk < log_bytes) {
    throw core::InputError("checkpoint: the dataset log '" + log_path.string() +
                           "' is missing or shorter than the snapshot expects");
  }
  std::ifstream in(log_path, std::ios::binary);
  std::string chunk;
  std::uint64_t hash = kLogHashStart, read = 0;
  std::uint64_t format2_hash = fnv1a(nullptr, 0);  // what a format-2 snapshot recorded
  IterationRecord r;
  while (read < log_bytes) {
    std::uint32_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!in || read + sizeof n + n > log_bytes) {
      throw core::InputError("checkpoint: the dataset log is corrupt");
    }
    chunk.resize(n);
    in.read(chunk.data(), n);
    if (!in) throw core::InputError("checkpoint: the dataset log is truncated");
    hash = log_hash(&n, sizeof n, hash);
    hash = log_hash(chunk.data(), chunk.size(), hash);
    if (format2) {
      format2_hash = fnv1a(&n, sizeof n, format2_hash);
      format2_hash = fnv1a(chunk.data(), chunk.size(), format2_hash);
    }
    read += sizeof n + n;
    const char* at = chunk.data();
    decode_record(at, chunk.data() + chunk.size(), r);
    trial.replay(r);
  }
  if ((format2 ? format2_hash : hash) != recorded_hash) {
    throw core::InputError("checkpoint: the dataset log does not match the snapshot (hash)");
  }
  trial.load_state(body);
  in.close();
  fs::resize_file(log_path, log_bytes);
  log_ = std::fopen(log_path.c_str(), "ab");
  if (!log_) {
    throw core::InputError("cannot append to '" + log_path.string() + "': " +
                           std::strerror(errno));
  }
  log_bytes_ = log_bytes;
  log_hash_ = hash;  // format 3's, whatever the snapshot's format
}

void Checkpoint::for_each_record(const std::function<void(const IterationRecord&)>& f) const {
  if (log_) std::fflush(log_);
  std::ifstream in(dir_ / "datasets.log", std::ios::binary);
  std::string chunk;
  IterationRecord r;
  std::uint64_t read = 0;
  while (read < log_bytes_) {
    std::uint32_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    chunk.resize(n);
    in.read(chunk.data(), n);
    if (!in) throw core::InputError("the dataset log is truncated");
    read += sizeof n + n;
    const char* at = chunk.data();
    decode_record(at, chunk.data() + chunk.size(), r);
    f(r);
  }
}

void Checkpoint::remove() {
  if (log_) std::fclose(log_);
  log_ = nullptr;
  fs::remove_all(dir_);
}

}  // namespace tooluse::learning
