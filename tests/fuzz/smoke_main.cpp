// The fuzz targets' short run in the test suite (any compiler): every file of a target's seed
// corpus, then deterministic mutations of each -- bit flips, cuts, repeats, inserted bytes,
// numbers swapped for extremes (NaN, Inf, huge, negative) -- through the target. A crash or an
// exception other than InputError ends the process with a failure; tools/fuzz.sh runs the
// same targets under libFuzzer for the long runs.
//
//   fuzz_smoke_<target> CORPUS_DIR MUTATIONS_PER_SEED [SEED]
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

struct XorShift {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  std::size_t below(std::size_t n) { return n ? std::size_t(next() % n) : 0; }
};

const char* const kExtremes[] = {"nan",    "inf",   "-inf",   "-1",
                                 "0",      "1e308", "-1e308", "99999999999999999999",
                                 "1e-320", "\"\"",  "[]",     "{}"};

std::string mutate(std::string s, XorShift& r) {
  const int kind = int(r.below(6));
  if (s.empty()) return std::string(1, char(r.below(256)));
  switch (kind) {
    case 0:  // flip a few bits
      for (int i = 0, n = 1 + int(r.below(8)); i < n; ++i)
        s[r.below(s.size())] ^= char(1 << r.below(8));
      break;
    case 1: {  // cut a range
      const std::size_t a = r.below(s.size()),
                        len = 1 + r.below(std::min<std::size_t>(64, s.size() - a));
      s.erase(a, len);
      break;
    }
    case 2: {  // repeat a range
      const std::size_t a = r.below(s.size()),
                        len = 1 + r.below(std::min<std::size_t>(256, s.size() - a));
      s.insert(a, s.substr(a, len));
      break;
    }
    case 3:  // random bytes in
      for (int i = 0, n = 1 + int(r.below(16)); i < n; ++i)
        s.insert(s.begin() + std::ptrdiff_t(r.below(s.size())), char(r.below(256)));
      break;
    case 4: {  // a number swapped for an extreme
      std::vector<std::size_t> starts;
      for (std::size_t i = 0; i < s.size(); ++i)
        if ((s[i] >= '0' && s[i] <= '9') && (i == 0 || !(s[i - 1] >= '0' && s[i - 1] <= '9')))
          starts.push_back(i);
      if (starts.empty()) break;
      const std::size_t a = starts[r.below(starts.size())];
      std::size_t b = a;
      while (b < s.size() && (std::isdigit(static_cast<unsigned char>(s[b])) || s[b] == '.' ||
                              s[b] == 'e' || s[b] == '-'))
        ++b;
      s.replace(a, b - a, kExtremes[r.below(std::size(kExtremes))]);
      break;
    }
    default:  // cut short
      s.resize(r.below(s.size()));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: " << argv[0] << " CORPUS_DIR MUTATIONS_PER_SEED [SEED]\n";
    return 2;
  }
  std::vector<std::filesystem::path> seeds;
  for (const auto& e : std::filesystem::directory_iterator(argv[1]))
    if (e.is_regular_file()) seeds.push_back(e.path());
  std::sort(seeds.begin(), seeds.end());
  if (seeds.empty()) {
    std::cerr << argv[1] << ": no seed inputs\n";
    return 2;
  }
  const long mutations = std::atol(argv[2]);
  XorShift rng{argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0x5eed5eedULL};
  long runs = 0;
  for (const auto& path : seeds) {
    std::ifstream in(path, std::ios::binary);
    const std::string seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
    ++runs;
    std::string current = seed;
    for (long k = 0; k < mutations; ++k) {
      // Mutations stack for a while, then start again from the seed.
      current = k % 8 == 0 ? mutate(seed, rng) : mutate(current, rng);
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(current.data()), current.size());
      ++runs;
    }
  }
  std::cout << runs << " inputs from " << seeds.size() << " seeds: no crash\n";
  return 0;
}
