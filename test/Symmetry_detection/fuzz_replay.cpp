// Drives fuzz_detect_symmetries.cpp without libFuzzer (GCC builds, CTest):
// runs every file of a corpus, then a seeded number of random mutations of
// them (bytes flipped, inserted, erased, repeated, cut; numbers of the text
// formats replaced by extreme ones), the same ones for the same seed. Each
// mutated input is written to `fuzz_replay_input` (in the working
// directory) before it runs, so that a crash leaves what caused it.
//
//   fuzz_replay CORPUS_DIR [--mutations N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

typedef std::vector<std::uint8_t> Input;

std::vector<Input> read_corpus(const std::string& directory)
{
  std::vector<std::filesystem::path> paths;
  for(const auto& entry : std::filesystem::directory_iterator(directory))
    if(entry.is_regular_file())
      paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end()); // the same order everywhere
  std::vector<Input> corpus;
  for(const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return corpus;
}

// a number of the text formats replaced by one at the limits of what the
// readers and the library must take or refuse
void replace_number(Input& x, std::mt19937& rng)
{
  static const char* const extremes[] = {"1e308", "-1e308", "nan", "inf", "-0", "1e-320", "4294967296",
                                         "2147483647", "-1", "0", "99999999999", "3.4e38"};
  std::vector<std::size_t> starts;
  for(std::size_t k = 1; k < x.size(); ++k)
    if(std::isdigit(x[k]) && !std::isdigit(x[k - 1]) && x[k - 1] != '.' && x[k - 1] != 'e')
      starts.push_back(k);
  if(starts.empty())
    return;
  const std::size_t begin = starts[rng() % starts.size()];
  std::size_t end = begin;
  while(end < x.size() && (std::isdigit(x[end]) || x[end] == '.' || x[end] == 'e' || x[end] == '-'))
    ++end;
  const char* e = extremes[rng() % (sizeof extremes / sizeof *extremes)];
  x.erase(x.begin() + begin, x.begin() + end);
  x.insert(x.begin() + begin, e, e + std::strlen(e));
}

void mutate_once(Input& x, std::mt19937& rng)
{
  auto at = [&](std::size_t n) { return n ? rng() % n : 0; };
  switch(rng() % 7) {
  case 0: // a bit (never the format selector's: mutations stay in a format)
    if(x.size() > 1)
      x[1 + at(x.size() - 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    break;
  case 1: // a byte
    if(x.size() > 1)
      x[1 + at(x.size() - 1)] = static_cast<std::uint8_t>(rng());
    break;
  case 2: { // random bytes inserted
    const std::size_t n = 1 + rng() % 8, p = 1 + at(x.size());
    for(std::size_t k = 0; k < n; ++k)
      x.insert(x.begin() + (std::min)(p, x.size()), static_cast<std::uint8_t>(rng()));
    break;
  }
  case 3: // a range erased
    if(x.size() > 2) {
      const std::size_t p = 1 + at(x.size() - 1), n = 1 + at((std::min<std::size_t>)(64, x.size() - p));
      x.erase(x.begin() + p, x.begin() + (std::min)(x.size(), p + n));
    }
    break;
  case 4: // a range repeated
    if(x.size() > 2 && x.size() < 65536) {
      const std::size_t p = 1 + at(x.size() - 1), n = 1 + at((std::min<std::size_t>)(256, x.size() - p));
      const Input piece(x.begin() + p, x.begin() + p + n);
      x.insert(x.begin() + p, piece.begin(), piece.end());
    }
    break;
  case 5: // cut short
    if(x.size() > 1)
      x.resize(1 + at(x.size() - 1));
    break;
  default:
    replace_number(x, rng);
  }
}

void run(const Input& x)
{
  LLVMFuzzerTestOneInput(x.data(), x.size());
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::fprintf(stderr, "usage: fuzz_replay CORPUS_DIR [--mutations N] [--seed S]\n");
    return 2;
  }
  std::size_t mutations = 0;
  unsigned seed = 1;
  for(int i = 2; i + 1 < argc; i += 2) {
    if(std::strcmp(argv[i], "--mutations") == 0)
      mutations = std::strtoul(argv[i + 1], nullptr, 10);
    else if(std::strcmp(argv[i], "--seed") == 0)
      seed = static_cast<unsigned>(std::strtoul(argv[i + 1], nullptr, 10));
  }
  const std::vector<Input> corpus = read_corpus(argv[1]);
  if(corpus.empty()) {
    std::fprintf(stderr, "fuzz_replay: no input in %s\n", argv[1]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  for(const Input& x : corpus)
    run(x);
  std::mt19937 rng(seed);
  for(std::size_t k = 0; k < mutations; ++k) {
    Input x = corpus[rng() % corpus.size()];
    for(unsigned n = 1 + rng() % 4; n > 0; --n)
      mutate_once(x, rng);
    std::ofstream("fuzz_replay_input", std::ios::binary).write(reinterpret_cast<const char*>(x.data()),
                                                                 static_cast<std::streamsize>(x.size()));
    run(x);
  }
  std::remove("fuzz_replay_input");
  std::printf("fuzz_replay: %zu corpus files and %zu mutations (seed %u) ran in %.1f s\n", corpus.size(), mutations, seed,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
