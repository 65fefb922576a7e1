// A main() for the fuzz entry points without libFuzzer (any compiler): runs every file of
// the given files and folders through LLVMFuzzerTestOneInput, so that ctest checks the
// committed corpus on every build. With --mutate it also runs, per file, every truncation
// and every single-byte overwrite with 0x00, 0xff and 0x80 (malformed CDR: cut short,
// wrong encapsulation, huge sequence lengths), deterministically.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::size_t run(const std::vector<std::uint8_t>& bytes, bool mutate) {
  LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  std::size_t runs = 1;
  if (!mutate) return runs;
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    LLVMFuzzerTestOneInput(bytes.data(), length);
    ++runs;
  }
  std::vector<std::uint8_t> changed = bytes;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    const std::uint8_t original = changed[i];
    for (const std::uint8_t value : {std::uint8_t{0x00}, std::uint8_t{0xff}, std::uint8_t{0x80}}) {
      if (value == original) continue;
      changed[i] = value;
      LLVMFuzzerTestOneInput(changed.data(), changed.size());
      ++runs;
    }
    changed[i] = original;
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  LLVMFuzzerInitialize(&argc, &argv);
  bool mutate = false;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--mutate") {
      mutate = true;
      continue;
    }
    const std::filesystem::path path(arg);
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    } else if (std::filesystem::is_regular_file(path)) {
      files.push_back(path);
    } else {
      std::fprintf(stderr, "no such file or folder: %s\n", arg.c_str());
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "no corpus files given\n");
    return 2;
  }
  std::size_t runs = 0;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    runs += run(bytes, mutate);
  }
  std::printf("%zu files, %zu inputs: no crash\n", files.size(), runs);
  return 0;
}
