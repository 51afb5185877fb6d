// Replays a libFuzzer target without libFuzzer: each file given, then
// pseudo-random inputs from a fixed seed (the same ones every run), so that
// a property fuzzer runs in `make test` with any compiler. Usage:
// REPLAY COUNT FILE...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: REPLAY COUNT FILE...\n", stderr);
    return 2;
  }
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 2;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::mt19937 random(1);
  const long count = std::strtol(argv[1], nullptr, 10);
  std::vector<std::uint8_t> input;
  for (long n = 0; n < count; ++n) {
    input.resize(random() % 80);
    for (std::uint8_t& byte : input) byte = static_cast<std::uint8_t>(random());
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::printf("%d files and %ld random inputs: no fault\n", argc - 2, count);
  return 0;
}
