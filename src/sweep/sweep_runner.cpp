#include "viabot/sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "viabot/io/output_writer.hpp"
#include "viabot/sweep/sweep_plot.hpp"

namespace viabot::sweep {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLogName = "runs.log";
constexpr const char* kSweepCopy = "sweep.yaml";
constexpr const char* kScenarioCopy = "scenario.yaml";

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string system_reason() { return std::strerror(errno); }

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct LogHeader {
  std::uint64_t identity = 0;
  std::int64_t runs = 0;
  ShardInfo shard;
  std::string sweep, scenario, scenario_directory;
};

std::string header_line(const SweepSpec& spec, const ShardInfo& shard) {
  const nlohmann::json j = {{"format", "viabot-sweep-log"},
                            {"version", 1},
                            {"identity", hex64(spec.identity)},
                            {"runs", spec.runs},
                            {"shard_index", shard.index},
                            {"shard_count", shard.count},
                            {"sweep", spec.sweep_name},
                            {"scenario", spec.scenario_name},
                            {"scenario_directory", spec.scenario_directory.string()}};
  const std::string text = j.dump(-1, ' ', true);
  return text + "\t" + hex64(fnv1a64(text)) + "\n";
}

std::optional<LogHeader> parse_header(std::string_view line) {
  const auto tab = line.rfind('\t');
  if (tab == std::string_view::npos) return std::nullopt;
  const auto text = line.substr(0, tab);
  if (hex64(fnv1a64(text)) != line.substr(tab + 1)) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.at("format") != "viabot-sweep-log" || j.at("version") != 1) return std::nullopt;
    LogHeader h;
    h.identity = std::stoull(j.at("identity").get<std::string>(), nullptr, 16);
    h.runs = j.at("runs").get<std::int64_t>();
    h.shard = {j.at("shard_index").get<std::int64_t>(), j.at("shard_count").get<std::int64_t>()};
    h.sweep = j.at("sweep").get<std::string>();
    h.scenario = j.at("scenario").get<std::string>();
    h.scenario_directory = j.at("scenario_directory").get<std::string>();
    return h;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The log's header and its longest valid prefix of records.
struct ParsedLog {
  std::optional<LogHeader> header;
  std::map<std::int64_t, RunRecord> records;
  std::size_t valid_bytes = 0;
};

ParsedLog parse_log(const std::string& bytes) {
  ParsedLog log;
  std::size_t pos = 0;
  bool first = true;
  while (pos < bytes.size()) {
    const auto nl = bytes.find('\n', pos);
    if (nl == std::string::npos) break;  // torn last line
    const std::string_view line(bytes.data() + pos, nl - pos);
    if (first) {
      log.header = parse_header(line);
      if (!log.header) return log;
      first = false;
    } else {
      auto r = from_log_line(line);
      if (!r || r->index < 0 || r->index >= log.header->runs ||
          r->index % log.header->shard.count != log.header->shard.index) {
        break;
      }
      log.records.emplace(r->index, std::move(*r));
    }
    pos = nl + 1;
    log.valid_bytes = pos;
  }
  return log;
}

void write_all(int fd, std::string_view bytes, const fs::path& path) {
  while (!bytes.empty()) {
    const auto n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoFailure(path.string() + ": cannot write: " + system_reason());
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void SweepOptions::validate() const {
  if (threads < 1 || threads > 1024) {
    throw InputError("sweep: --threads must be in [1, 1024] (got " + std::to_string(threads) + ")");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw InputError("sweep: --shard-index must be in [0, shard-count) and --shard-count >= 1 (got index " +
                     std::to_string(shard.index) + ", count " + std::to_string(shard.count) + ")");
  }
}

struct SweepFolder::State {
  State(const SweepSpec& s, fs::path d, const ShardInfo& sh, OutputDirectory o)
      : spec(s), dir(std::move(d)), shard(sh), out(std::move(o)) {}
  SweepSpec spec;
  fs::path dir;
  ShardInfo shard;
  OutputDirectory out;
  int fd = -1;
  std::atomic<bool> syncing{false};
  std::atomic<std::int64_t> last_sync_ns{0};
  std::map<std::int64_t, RunRecord> records;
  std::int64_t reused = 0;
  std::int64_t shard_size = 0;
  ~State() {
    if (fd >= 0) ::close(fd);
  }
};

SweepFolder::SweepFolder(std::unique_ptr<State> state) : state_(std::move(state)) {}
SweepFolder::SweepFolder(SweepFolder&&) noexcept = default;
SweepFolder& SweepFolder::operator=(SweepFolder&&) noexcept = default;
SweepFolder::~SweepFolder() = default;

SweepFolder SweepFolder::open(const SweepSpec& spec, const fs::path& dir, const ShardInfo& shard, bool force) {
  const fs::path log_path = dir / kLogName;
  ParsedLog log;
  bool resume = false;
  std::error_code ec;
  if (fs::exists(log_path, ec)) {
    log = parse_log(read_file(log_path));
    const auto& h = log.header;
    resume = h && h->identity == spec.identity && h->runs == spec.runs && h->shard.index == shard.index &&
             h->shard.count == shard.count;
    if (!resume && h && !force) {
      throw OutputError(dir.string() + ": holds another sweep's runs (" + h->sweep + " on " + h->scenario +
                        ", shard " + std::to_string(h->shard.index) + " of " + std::to_string(h->shard.count) +
                        "); use another folder, or --force to start over");
    }
  }
  // The folder's cleanup deletes every file an earlier sweep wrote there
  // (its table, plots and summary: a folder being filled holds none of them
  // stale) but, on a resume, the log and the copies of its files.
  const std::vector<std::string> resumed = {kLogName, kSweepCopy, kScenarioCopy};
  auto state = std::make_unique<State>(
      spec, dir, shard,
      OutputDirectory::create(dir, force, OutputKind::kSweep,
                              resume ? std::span<const std::string>(resumed) : std::span<const std::string>()));
  state->out.write_file(kSweepCopy, spec.sweep_text);
  state->out.write_file(kScenarioCopy, spec.scenario_text);
  state->out.claim(kLogName);
  // Starting anew, a log that is still there is a user's, which --force
  // replaces (claim() refused it otherwise).
  if (!resume && ::unlink(log_path.c_str()) != 0 && errno != ENOENT) {
    throw IoFailure(log_path.string() + ": cannot delete: " + system_reason());
  }
  state->fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (state->fd < 0) throw IoFailure(log_path.string() + ": cannot open: " + system_reason());
  if (resume) {
    if (::ftruncate(state->fd, static_cast<off_t>(log.valid_bytes)) != 0) {
      throw IoFailure(log_path.string() + ": cannot cut the torn last line: " + system_reason());
    }
    state->records = std::move(log.records);
    state->reused = static_cast<std::int64_t>(state->records.size());
  } else {
    write_all(state->fd, header_line(spec, shard), log_path);
    if (::fdatasync(state->fd) != 0) throw IoFailure(log_path.string() + ": cannot sync: " + system_reason());
    sync_directory(dir);
  }
  state->shard_size = spec.runs / shard.count + (shard.index < spec.runs % shard.count ? 1 : 0);
  return SweepFolder(std::move(state));
}

std::vector<std::int64_t> SweepFolder::pending() const {
  std::vector<std::int64_t> out;
  for (std::int64_t k = state_->shard.index; k < state_->spec.runs; k += state_->shard.count) {
    if (!state_->records.contains(k)) out.push_back(k);
  }
  return out;
}

std::int64_t SweepFolder::shard_size() const { return state_->shard_size; }
std::int64_t SweepFolder::done() const { return static_cast<std::int64_t>(state_->records.size()); }
std::int64_t SweepFolder::reused() const { return state_->reused; }

void SweepFolder::record(RunRecord record) {
  VIABOT_ASSERT(record.index % state_->shard.count == state_->shard.index, "a record of this shard");
  if (state_->records.contains(record.index)) return;
  const fs::path log_path = state_->dir / kLogName;
  write_all(state_->fd, to_log_line(record), log_path);
  state_->records.emplace(record.index, std::move(record));
}

void SweepFolder::sync() const {
  if (::fdatasync(state_->fd) != 0) {
    throw IoFailure((state_->dir / kLogName).string() + ": cannot sync: " + system_reason());
  }
}

void SweepFolder::sync_if_due() const {
  using Clock = std::chrono::steady_clock;
  const std::int64_t now =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
  const auto interval = static_cast<std::int64_t>(kSyncInterval * 1e9);
  if (now - state_->last_sync_ns.load() < interval) return;
  if (state_->syncing.exchange(true)) return;  // another thread is syncing
  struct Release {
    std::atomic<bool>& flag;
    ~Release() { flag = false; }
  } release{state_->syncing};
  state_->last_sync_ns = now;
  sync();
}

std::optional<nlohmann::json> SweepFolder::finish() {
  sync();  // every record durable, finished or not (sync_if_due() may have skipped the last)
  if (done() < shard_size()) return std::nullopt;
  std::vector<RunRecord> records;
  records.reserve(state_->records.size());
  for (const auto& [k, r] : state_->records) records.push_back(r);
  state_->out.write_file("runs.csv", runs_csv(state_->spec, records));
  for (const auto& m : metric_columns()) {
    std::vector<double> values;
    for (const auto& r : records) {
      if (!r.completed) continue;
      if (const auto v = m.value(r)) values.push_back(*v);
    }
    if (!values.empty()) {
      state_->out.write_file(std::string("hist_") + m.name + ".png", metric_histogram_png(m.name, values));
    }
  }
  auto summary = sweep_summary(state_->spec, records, state_->shard);
  state_->out.write_summary(summary);
  return summary;
}

void execute_local(const SweepSpec& spec, std::span<const std::int64_t> pending, int threads,
                   const std::function<void(RunRecord)>& sink, const std::function<void()>& after) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  auto work = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      RunRecord r = evaluate_run(spec, pending[i]);
      try {
        {
          std::lock_guard lock(mutex);
          if (stop.load()) return;
          sink(std::move(r));
        }
        if (after) after();
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const auto n = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), pending.size());
  if (n <= 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (std::size_t t = 0; t < n; ++t) pool.emplace_back(work);
  }
  if (error) std::rethrow_exception(error);
}

SweepResult run_sweep(const SweepSpec& spec, const fs::path& out, const SweepOptions& options) {
  options.validate();
  auto folder = SweepFolder::open(spec, out, options.shard, options.force);
  auto pending = folder.pending();
  if (options.max_new_runs >= 0 && static_cast<std::int64_t>(pending.size()) > options.max_new_runs) {
    pending.resize(static_cast<std::size_t>(options.max_new_runs));
  }
  SweepResult result;
  result.runs_in_shard = folder.shard_size();
  result.runs_reused = folder.reused();
  execute_local(
      spec, pending, options.threads,
      [&](RunRecord r) {
        folder.record(std::move(r));
        ++result.runs_executed;
        if (options.progress) options.progress(folder.done(), folder.shard_size());
      },
      [&folder] { folder.sync_if_due(); });
  if (auto summary = folder.finish()) {
    result.complete = true;
    result.summary = std::move(*summary);
  }
  return result;
}

SweepFolderContents read_sweep_folder(const fs::path& dir) {
  const fs::path log_path = dir / kLogName;
  std::error_code ec;
  if (!fs::exists(log_path, ec)) throw InputError(dir.string() + ": not a sweep folder (it has no runs.log)");
  auto log = parse_log(read_file(log_path));
  if (!log.header) throw InputError(log_path.string() + ": the header line is missing or corrupt");
  const std::string sweep_text = read_file(dir / kSweepCopy);
  const std::string scenario_text = read_file(dir / kScenarioCopy);
  SweepFolderContents c{parse_sweep(sweep_text, log.header->sweep, scenario_text, log.header->scenario,
                                    log.header->scenario_directory),
                        log.header->shard, std::move(log.records)};
  if (c.spec.identity != log.header->identity) {
    throw InputError(dir.string() + ": sweep.yaml or scenario.yaml no longer match runs.log (edited after the run)");
  }
  return c;
}

nlohmann::json merge_sweeps(std::span<const fs::path> dirs, const fs::path& out, bool force) {
  if (dirs.empty()) throw InputError("sweep merge: give at least one sweep folder");
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (fs::equivalent(dirs[i], dirs[j], ec)) {
        throw InputError("sweep merge: " + dirs[i].string() + " and " + dirs[j].string() +
                         " are the same folder; give each shard's folder once");
      }
    }
  }
  std::optional<SweepSpec> spec;
  std::map<std::int64_t, RunRecord> all;
  for (const auto& dir : dirs) {
    auto c = read_sweep_folder(dir);
    if (spec && c.spec.identity != spec->identity) {
      throw InputError("sweep merge: " + dir.string() + " holds another sweep than " + dirs[0].string() +
                       " (different sweep or scenario file)");
    }
    for (auto& [k, r] : c.records) {
      const auto [it, inserted] = all.emplace(k, r);
      if (!inserted && !(it->second == r)) {
        throw InputError("sweep merge: run " + std::to_string(k) + " differs between the folders (" +
                         dir.string() + ")");
      }
    }
    if (!spec) spec = std::move(c.spec);
  }
  if (static_cast<std::int64_t>(all.size()) != spec->runs) {
    std::int64_t first_missing = 0;
    while (all.contains(first_missing)) ++first_missing;
    throw InputError("sweep merge: the folders hold " + std::to_string(all.size()) + " of " +
                     std::to_string(spec->runs) + " runs (run " + std::to_string(first_missing) +
                     " is missing: merge every shard, each finished or resumed to the end)");
  }
  auto folder = SweepFolder::open(*spec, out, ShardInfo{}, force);
  for (auto& [k, r] : all) folder.record(std::move(r));
  folder.sync();
  auto summary = folder.finish();
  VIABOT_ASSERT(summary.has_value(), "every run is recorded");
  return *summary;
}

RunResult replay_run(const fs::path& dir, std::int64_t run, const RunRequest& request) {
  const auto c = read_sweep_folder(dir);
  if (run < 0 || run >= c.spec.runs) {
    throw InputError("sweep replay: --run " + std::to_string(run) + " is not a run of " + dir.string() +
                     " (allowed: 0 to " + std::to_string(c.spec.runs - 1) + ")");
  }
  return run_scenario(run_scenario_spec(c.spec, run), request);
}

}  // namespace viabot::sweep
