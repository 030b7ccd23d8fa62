// A plain driver for libFuzzer entry points, for builds without libFuzzer (gcc, the CI
// default): feeds every file of the given directories (or files) to LLVMFuzzerTestOneInput,
// then a deterministic mutation loop: for each seed, N variants made with a seeded
// std::mt19937 by byte flips, insertions, deletions, duplications and splices of two seeds.
//
// Usage: fuzz_replay [--mutations N] [--seed S] [--max-len L] [--budget SECONDS] PATH...
// A time budget bounds the mutation phase (the seeds themselves always run). When an input
// throws out of the entry point or kills the process (abort, crash), it is written to
// fuzz-replay-crash.bin in the working directory and the exit status is non-zero.

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

// The input being run, for the crash handler (plain globals: read from a signal handler).
const char* gCurrentData = nullptr;
size_t gCurrentSize = 0;
const char kCrashFile[] = "fuzz-replay-crash.bin";

// Writes the current input to kCrashFile; only async-signal-safe calls.
void saveCurrentInput() {
  int fd = ::open(kCrashFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  size_t done = 0;
  while (done < gCurrentSize) {
    ssize_t n = ::write(fd, gCurrentData + done, gCurrentSize - done);
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  ::close(fd);
}

// On a fatal signal: save the input, say so, and die with the same signal.
extern "C" void onFatalSignal(int sig) {
  saveCurrentInput();
  const char msg[] = "fuzz_replay: fatal signal; input saved to fuzz-replay-crash.bin\n";
  (void)!::write(2, msg, sizeof msg - 1);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Runs one input; returns false (after saving it) when it throws out of the entry point.
bool runOne(const std::string& input, const std::string& what) {
  gCurrentData = input.data();
  gCurrentSize = input.size();
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
  } catch (const std::exception& e) {
    saveCurrentInput();
    std::fprintf(stderr, "fuzz_replay: %s: uncaught exception: %s\ninput saved to %s\n",
                 what.c_str(), e.what(), kCrashFile);
    return false;
  } catch (...) {
    saveCurrentInput();
    std::fprintf(stderr, "fuzz_replay: %s: uncaught non-standard exception\ninput saved to %s\n",
                 what.c_str(), kCrashFile);
    return false;
  }
  return true;
}

// Byte strings that make mutations likelier to stay near valid input of the entry points.
const std::vector<std::string> kTokens = {
    "{", "}", "[", "]", ",", ":", "\"", "0", "1", "-1", "1e308", "0.5", "null", "true", "[]", "{}",
    "\"id\": ", "\"kind\": ", "\"dim\": 2", "\"e\": ", "\"ref\": \"#A\"", "\"inputs\": [\"u\"]",
    ".", "(", ")", "+", "*", "^", "/", "if(", "t", "x[2]", "sin(", " ", "\n", "\\u0000",
    // STL, visual scripts, IPC lines.
    "solid ", "facet normal 0 0 1 ", "vertex 1 0 0 ", "endloop ", "endfacet ", "joint 2 ",
    "part p box 1 1 1 link 0", " axis 0 0 1", "STEP 1 0 ", "REPLY 1 0 ", "ERROR 0 syntax ", "nan"};

// One random edit of `s`; `seeds` are the splice partners.
void mutateOnce(std::string& s, const std::vector<std::string>& seeds, std::mt19937& rng) {
  auto pick = [&](size_t n) {
    return n == 0 ? size_t{0} : std::uniform_int_distribution<size_t>(0, n - 1)(rng);
  };
  switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
    case 0:  // flip one bit
      if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
      break;
    case 1:  // replace a byte by a random one
      if (!s.empty()) s[pick(s.size())] = static_cast<char>(pick(256));
      break;
    case 2:  // insert a random byte
      s.insert(s.begin() + static_cast<long>(pick(s.size() + 1)), static_cast<char>(pick(256)));
      break;
    case 3:  // insert a token
      s.insert(pick(s.size() + 1), kTokens[pick(kTokens.size())]);
      break;
    case 4: {  // delete a range of up to 16 bytes
      if (s.empty()) break;
      size_t at = pick(s.size());
      s.erase(at, 1 + pick(std::min<size_t>(16, s.size() - at)));
      break;
    }
    case 5: {  // duplicate a range of up to 64 bytes in place
      if (s.empty()) break;
      size_t at = pick(s.size());
      std::string chunk = s.substr(at, 1 + pick(64));
      s.insert(pick(s.size() + 1), chunk);
      break;
    }
    case 6: {  // splice: a prefix of s and a suffix of another seed
      const std::string& other = seeds[pick(seeds.size())];
      s = s.substr(0, pick(s.size() + 1)) + other.substr(pick(other.size() + 1));
      break;
    }
    default: {  // copy a range of another seed into s
      const std::string& other = seeds[pick(seeds.size())];
      if (other.empty()) break;
      size_t at = pick(other.size());
      s.insert(pick(s.size() + 1), other.substr(at, 1 + pick(128)));
      break;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Options and paths.
  long mutations = 2000;
  unsigned seedValue = 20240601u;
  size_t maxLen = 4096;
  double budget = 15.0;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fuzz_replay: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--mutations")
      mutations = std::stol(next());
    else if (a == "--seed")
      seedValue = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--max-len")
      maxLen = std::stoul(next());
    else if (a == "--budget")
      budget = std::stod(next());
    else
      paths.push_back(a);
  }

  // Seeds: every regular file of the given directories (sorted, for determinism) and files.
  std::vector<std::pair<std::string, std::string>> seeds;  // name, bytes
  for (const auto& p : paths) {
    std::vector<fs::path> files;
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::directory_iterator(p))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "fuzz_replay: %s: no such file or directory\n", p.c_str());
      return 2;
    }
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      seeds.emplace_back(f.string(), std::string(std::istreambuf_iterator<char>(in), {}));
    }
  }
  if (seeds.empty()) {
    std::fprintf(stderr, "fuzz_replay: no inputs\n");
    return 2;
  }

  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL})
    std::signal(sig, onFatalSignal);

  // Phase 1: the seeds themselves.
  for (const auto& [name, bytes] : seeds)
    if (!runOne(bytes, name)) return 1;

  // Phase 2: deterministic mutations, bounded by the time budget.
  std::vector<std::string> bytesOnly;
  for (const auto& s : seeds)
    bytesOnly.push_back(s.second);
  std::mt19937 rng(seedValue);
  const auto start = std::chrono::steady_clock::now();
  long runs = 0;
  bool outOfTime = false;
  for (size_t k = 0; k < seeds.size() && !outOfTime; ++k) {
    for (long v = 0; v < mutations; ++v) {
      if ((v & 63) == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              budget) {
        outOfTime = true;
        break;
      }
      std::string input = seeds[k].second;
      int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e)
        mutateOnce(input, bytesOnly, rng);
      if (input.size() > maxLen) input.resize(maxLen);
      if (!runOne(input, seeds[k].first + " variant " + std::to_string(v))) return 1;
      ++runs;
    }
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fuzz_replay: %zu seeds, %ld mutated inputs in %.1f s%s\n", seeds.size(), runs,
              seconds, outOfTime ? " (time budget reached)" : "");
  return 0;
}
