// Mutation fuzzing of the three TOML readers (issue 19, part 3): every shipped scene, device file
// and calibration plan in cases/, mutated (bytes flipped, inserted and deleted, TOML tokens
// inserted, numbers replaced by extreme values, lines deleted, duplicated and swapped) and
// truncated, is fed to its reader in this process. Each input must be accepted, or refused with
// an input::InputError whose message is one line that starts with a file name and either a
// line:column or a quoted key; anything else (another exception, a crash, an input that takes
// more than 5 s) fails, and the input is written out (WECSPH_FUZZ_KEEP folder, default the
// temporary folder) to be kept in tests/data/fuzz/<kind>/ as a regression file.
//
// The generator is seeded (kSeed) and portable (SplitMix64, no std distributions), so a run
// makes the same inputs everywhere. WECSPH_FUZZ_COUNT overrides the count per kind (10 000).
// Scenes are read with domain.max_particles lowered to kSceneParticleCap so that an accepted
// mutation (dp halved, a tank made larger) costs milliseconds: the whole reader still runs; a
// scene over the cap is refused by the particle-budget check, before particles are made.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <toml++/toml.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WECSPH_FUZZ_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define WECSPH_FUZZ_ASAN 1
#endif
#ifdef WECSPH_FUZZ_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

#include "calibration/calibration_plan.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "rom/device_file.hpp"
#include "sph/scene/scene.hpp"
#include "tests/sph/wec_process.hpp"

namespace wec {
namespace {

namespace fs = std::filesystem;
using input::InputError;

constexpr std::uint64_t kSeed = 0x19f022c0ffee2026ULL;
constexpr std::size_t kCountPerKind = 10000;
constexpr double kHangSeconds = 5.0;
constexpr long long kSceneParticleCap = 20000;

enum class Kind { scene, device, plan };

const char* kind_name(Kind k) {
  return k == Kind::scene ? "scene" : k == Kind::device ? "device" : "plan";
}

Kind kind_of(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.ends_with(".plan.toml")) return Kind::plan;
  if (name.ends_with(".sph.toml") || name.ends_with(".linear-theory.toml")) return Kind::device;
  return Kind::scene;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- the generator ----

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

// Tokens that change a TOML file's structure or stress a reader's number handling.
const std::vector<std::string>& tokens() {
  static const std::vector<std::string> t = {
      "[",    "]",     "[[",    "]]", "=",          "\"",   "'",    "\"\"\"", "\n",  "#",
      ",",    "{",     "}",     ".",  "-",          "+",    "0",    "1e999",  "nan", "-inf",
      "inf",  "true",  "false", "\\", "\\u0000",    "\xff", "\xc3", "\t",     "\r",  "a.b",
      "name", "=\"\"", "[]",    "{}", "1979-05-27", "0x7f", "1_000"};
  return t;
}

// Numbers that sit at a reader's limits: zero, signs, extremes, non-finite, integer overflow.
const std::vector<std::string>& extreme_numbers() {
  static const std::vector<std::string> n = {"0",
                                             "-0",
                                             "0.0",
                                             "-1",
                                             "1",
                                             "2",
                                             "3",
                                             "-1e-300",
                                             "1e-300",
                                             "1e-12",
                                             "1e308",
                                             "-1e308",
                                             "1e300",
                                             "nan",
                                             "inf",
                                             "-inf",
                                             "9223372036854775807",
                                             "-9223372036854775808",
                                             "1e20",
                                             "4294967296",
                                             "2147483648",
                                             "0.5",
                                             "1e6",
                                             "100000",
                                             "-2.5"};
  return n;
}

// Spans of digits (with sign, '.', exponent) in the text.
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isdigit(static_cast<unsigned char>(s[i])) &&
        (i == 0 || !std::isalpha(static_cast<unsigned char>(s[i - 1])))) {
      std::size_t j = i;
      while (j < s.size() &&
             (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == 'e' ||
              s[j] == 'E' || s[j] == '_' ||
              ((s[j] == '-' || s[j] == '+') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
        ++j;
      std::size_t b = i;
      if (b > 0 && (s[b - 1] == '-' || s[b - 1] == '+')) --b;
      out.emplace_back(b, j - b);
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> line_spans(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t from = 0;
  while (from < s.size()) {
    const std::size_t nl = s.find('\n', from);
    const std::size_t end = nl == std::string::npos ? s.size() : nl + 1;
    out.emplace_back(from, end - from);
    from = end;
  }
  return out;
}

void mutate_once(std::string& s, SplitMix64& rng) {
  const std::size_t n = s.size();
  switch (rng.below(10)) {
    case 0:  // flip bits of one byte
      if (n) s[rng.below(n)] ^= static_cast<char>(1u << rng.below(8));
      break;
    case 1:  // delete a span
      if (n) {
        const std::size_t at = rng.below(n);
        s.erase(at, 1 + rng.below(16));
      }
      break;
    case 2:  // insert a random byte
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(rng.below(n + 1)),
               static_cast<char>(rng.below(256)));
      break;
    case 3:
    case 4:  // insert a TOML token
      s.insert(rng.below(n + 1), tokens()[rng.below(tokens().size())]);
      break;
    case 5:
    case 6: {  // replace a number by an extreme value
      const auto spans = number_spans(s);
      if (spans.empty()) break;
      const auto [at, len] = spans[rng.below(spans.size())];
      s.replace(at, len, extreme_numbers()[rng.below(extreme_numbers().size())]);
      break;
    }
    case 7: {  // delete a line
      const auto lines = line_spans(s);
      if (lines.empty()) break;
      const auto [at, len] = lines[rng.below(lines.size())];
      s.erase(at, len);
      break;
    }
    case 8: {  // duplicate a line somewhere else
      const auto lines = line_spans(s);
      if (lines.empty()) break;
      const auto [at, len] = lines[rng.below(lines.size())];
      const std::string line = s.substr(at, len) + (s[at + len - 1] == '\n' ? "" : "\n");
      const auto to = lines[rng.below(lines.size())].first;
      s.insert(to, line);
      break;
    }
    default: {  // swap two lines
      auto lines = line_spans(s);
      if (lines.size() < 2) break;
      std::size_t a = rng.below(lines.size()), b = rng.below(lines.size());
      if (a == b) break;
      if (a > b) std::swap(a, b);
      const std::string la = s.substr(lines[a].first, lines[a].second);
      const std::string lb = s.substr(lines[b].first, lines[b].second);
      if (la.back() != '\n' || lb.back() != '\n') break;
      s.replace(lines[b].first, lines[b].second, la);
      s.replace(lines[a].first, lines[a].second, lb);
      break;
    }
  }
}

// One in eight inputs is a truncation of the original, the others 1 to 4 mutations of it (one in
// four of those then truncated too).
std::string make_input(const std::string& original, SplitMix64& rng) {
  std::string s = original;
  if (rng.below(8) == 0) return s.substr(0, rng.below(s.size() + 1));
  const std::size_t k = 1 + rng.below(4);
  for (std::size_t i = 0; i < k; ++i) mutate_once(s, rng);
  if (rng.below(4) == 0) s.resize(rng.below(s.size() + 1));
  return s;
}

// ---- the harness: save the input on a crash or a hang ----

std::string g_keep_path;                 // where the input being read is written on failure
std::string g_current;                   // the input being read
std::atomic<long long> g_started_ns{0};  // 0: no input being read
std::atomic<bool> g_watch{false};

long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void write_current_input() {  // async-signal-safe: open/write/close only
  const int fd = ::open(g_keep_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  std::size_t done = 0;
  while (done < g_current.size()) {
    const ssize_t w = ::write(fd, g_current.data() + done, g_current.size() - done);
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
  ::close(fd);
  const char msg[] = "\nfuzz: the input being read was written to ";
  [[maybe_unused]] ssize_t r = ::write(2, msg, sizeof msg - 1);
  r = ::write(2, g_keep_path.data(), g_keep_path.size());
  r = ::write(2, "\n", 1);
}

extern "C" void on_fatal_signal(int sig) {
  if (g_started_ns.load() != 0) write_current_input();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

#ifdef WECSPH_FUZZ_ASAN
extern "C" void on_sanitizer_death() {
  if (g_started_ns.load() != 0) write_current_input();
}
#endif

class Harness {
 public:
  explicit Harness(Kind kind) {
    const char* dir = std::getenv("WECSPH_FUZZ_KEEP");
    const fs::path keep = dir ? fs::path(dir) : fs::temp_directory_path();
    fs::create_directories(keep);
    g_keep_path = (keep / file_name(kind)).string();
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, on_fatal_signal);
#ifdef WECSPH_FUZZ_ASAN
    __sanitizer_set_death_callback(on_sanitizer_death);
#endif
    g_watch = true;
    watchdog_ = std::thread([] {
      while (g_watch.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        const long long t0 = g_started_ns.load();
        if (t0 != 0 && (now_ns() - t0) * 1e-9 > kHangSeconds) {
          write_current_input();
          const char msg[] = "fuzz: an input took more than 5 s (a hang)\n";
          [[maybe_unused]] ssize_t r = ::write(2, msg, sizeof msg - 1);
          std::abort();
        }
      }
    });
  }
  ~Harness() {
    g_watch = false;
    watchdog_.join();
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
  }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  static void begin(const std::string& input) {
    g_current = input;
    g_started_ns = now_ns();
  }
  static void end() {
    g_started_ns = 0;
  }

 private:
  static std::string file_name(Kind kind) {
    return std::string("wecsph_fuzz_") + kind_name(kind) + "_" + std::to_string(::getpid()) +
           ".toml";
  }
  std::thread watchdog_;
};

// ---- reading one input ----

struct Outcome {
  bool accepted = false;
  std::string refusal;  // InputError's message
  std::string failure;  // non-empty: a finding (another exception, a malformed message)
};

// A refusal names where: "FILE:LINE:COL: ..." or "FILE: ... 'KEY' ...", one line.
std::string check_refusal(const std::string& message) {
  if (message.empty()) return "an empty InputError message";
  if (message.find('\n') != std::string::npos) return "a multi-line InputError message";
  static const std::regex located(R"(^[^:\s][^:]*:[0-9]+:[0-9]+: .+)");
  static const std::regex keyed(R"(^[^:\s][^:]*: .*'[^']+'.*)");
  if (std::regex_match(message, located) || std::regex_match(message, keyed)) return "";
  return "an InputError that names neither FILE:LINE:COL nor a key";
}

// The calibration plan reader resolves the plan's relative paths from its folder: mutated plans
// are written into a folder whose every entry links to the same entry of cases/.
class PlanFolder {
 public:
  PlanFolder() : dir_(sph::scenetest::scratch_dir("fuzz_plans")) {
    const fs::path cases = fs::path(WECSPH_SOURCE_DIR) / "cases";
    for (const auto& e : fs::directory_iterator(cases))
      fs::create_symlink(e.path(), dir_ / e.path().filename());
  }
  ~PlanFolder() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  PlanFolder(const PlanFolder&) = delete;
  PlanFolder& operator=(const PlanFolder&) = delete;
  fs::path write(const std::string& text) const {
    const fs::path p = dir_ / "fuzzed.plan.toml";
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
    return p;
  }

 private:
  fs::path dir_;
};

Outcome read_one(Kind kind, const std::string& text, const std::string& name,
                 const PlanFolder* plans) {
  Outcome o;
  Harness::begin(text);
  try {
    if (kind == Kind::scene) {
      auto dict = input::Dictionary::from_string(text, name);
      try {
        dict->set("domain.max_particles=" + std::to_string(kSceneParticleCap));
      } catch (const InputError&) {  // no [domain] table: the reader refuses the scene below
      }
      const sph::Scene scene = sph::build_scene(*dict);
    } else if (kind == Kind::device) {
      auto dict = input::Dictionary::from_string(text, name);
      const rom::Device device = rom::read_device(*dict);
    } else {
      const calibration::CalibrationPlan plan =
          calibration::read_calibration_plan(plans->write(text).string());
    }
    o.accepted = true;
  } catch (const InputError& e) {
    o.refusal = e.what();
    o.failure = check_refusal(o.refusal);
    if (!o.failure.empty()) o.failure += ": " + o.refusal;
  } catch (const std::exception& e) {
    o.failure = std::string("an exception that is not an InputError: ") + e.what();
  } catch (...) {
    o.failure = "an exception that is not a std::exception";
  }
  Harness::end();
  return o;
}

std::vector<fs::path> shipped(Kind kind) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(WECSPH_SOURCE_DIR) / "cases"))
    if (e.path().extension() == ".toml" && kind_of(e.path()) == kind) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count_per_kind() {
  if (const char* c = std::getenv("WECSPH_FUZZ_COUNT")) return std::strtoul(c, nullptr, 10);
  return kCountPerKind;
}

void fuzz(Kind kind) {
  const auto files = shipped(kind);
  ASSERT_FALSE(files.empty());
  std::vector<std::string> originals;
  for (const auto& f : files) originals.push_back(slurp(f));
  std::unique_ptr<PlanFolder> plans;
  if (kind == Kind::plan) plans = std::make_unique<PlanFolder>();
  Harness harness(kind);
  SplitMix64 rng(kSeed ^ static_cast<std::uint64_t>(kind));
  const std::size_t n = count_per_kind();
  std::size_t accepted = 0, failures = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f = i % files.size();
    const std::string input = make_input(originals[f], rng);
    const Outcome o = read_one(kind, input, files[f].string(), plans.get());
    accepted += o.accepted;
    if (!o.failure.empty() && failures++ < 5) {
      const fs::path keep = fs::path(g_keep_path).replace_extension(std::to_string(i) + ".toml");
      std::ofstream(keep, std::ios::binary) << input;
      ADD_FAILURE() << kind_name(kind) << " input " << i << " (a mutation of " << files[f]
                    << ", kept as " << keep << "): " << o.failure;
    }
  }
  EXPECT_EQ(failures, 0u);
  // the unmutated files are accepted (else the mutations explore nothing past the first error)
  for (std::size_t f = 0; f < files.size(); ++f) {
    const Outcome o = read_one(kind, originals[f], files[f].string(), plans.get());
    EXPECT_TRUE(o.accepted ||
                (kind == Kind::scene && o.refusal.find("max_particles") != std::string::npos))
        << files[f] << ": " << o.refusal << o.failure;
  }
  std::printf("fuzz %s: %zu inputs from %zu files, %zu accepted, %zu refused, %zu findings\n",
              kind_name(kind), n, files.size(), accepted, n - accepted - failures, failures);
}

TEST(FuzzReaders, MutatedScenesAreAcceptedOrRefusedWithALocation) {
  fuzz(Kind::scene);
}
TEST(FuzzReaders, MutatedDeviceFilesAreAcceptedOrRefusedWithALocation) {
  fuzz(Kind::device);
}
TEST(FuzzReaders, MutatedPlansAreAcceptedOrRefusedWithALocation) {
  fuzz(Kind::plan);
}

// ---- the inputs that found bugs ----

std::vector<fs::path> regression_files(Kind kind) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(WECSPH_SOURCE_DIR) / "tests/data/fuzz" / kind_name(kind);
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, KeptInputsAreAcceptedOrRefusedWithALocation) {
  std::size_t n = 0;
  for (Kind kind : {Kind::scene, Kind::device, Kind::plan}) {
    std::unique_ptr<PlanFolder> plans;
    if (kind == Kind::plan) plans = std::make_unique<PlanFolder>();
    Harness harness(kind);
    for (const auto& f : regression_files(kind)) {
      const Outcome o = read_one(kind, slurp(f), f.string(), plans.get());
      EXPECT_TRUE(o.failure.empty()) << f << ": " << o.failure;
      ++n;
    }
  }
  EXPECT_GT(n, 0u) << "tests/data/fuzz/ holds no regression inputs";
}

// The CLI refuses a refused input with exit status 2 and the reader's one-line message.
TEST(FuzzRegressions, TheCliRefusesKeptInputsWithExitStatusTwo) {
  const auto scratch = sph::scenetest::scratch_dir("fuzz_cli");
  std::size_t n = 0;
  for (Kind kind : {Kind::scene, Kind::device, Kind::plan}) {
    std::unique_ptr<PlanFolder> plans;
    if (kind == Kind::plan) plans = std::make_unique<PlanFolder>();
    for (const auto& f : regression_files(kind)) {
      const std::string text = slurp(f);
      const Outcome o = read_one(kind, text, f.string(), plans.get());
      if (o.accepted) continue;
      std::string args;
      if (kind == Kind::scene)
        args = "run '" + f.string() + "' --out '" + (scratch / "run").string() +
               "' --set domain.max_particles=" + std::to_string(kSceneParticleCap);
      else if (kind == Kind::device)
        args = "optimise '" + f.string() + "' --wave regular --H 0.1 --T 2.8 --out '" +
               (scratch / "opt").string() + "'";
      else
        args = "calibrate '" + plans->write(text).string() + "'";
      const auto r = sph::scenetest::run_wec(args, scratch);
      EXPECT_EQ(r.status, 2) << f << "\n" << r.err;
      EXPECT_NE(r.err.find(o.refusal.substr(0, o.refusal.find(':'))), std::string::npos)
          << f << ": the CLI's message does not name the file:\n"
          << r.err;
      ++n;
    }
  }
  EXPECT_GT(n, 0u) << "no kept input is refused";
}

}  // namespace
}  // namespace wec
