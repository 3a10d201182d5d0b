// A fuzz target without libFuzzer (builds with other compilers): runs LLVMFuzzerTestOneInput once
// on every file named or found (recursively) in the folders named, as libFuzzer does with
// -runs=0, so that ctest replays the seed corpus and the regression inputs in every build. An
// input that takes over kSecondsPerInput ends the process (SIGALRM), as libFuzzer's -timeout
// does in scripts/fuzz.sh: a hang fails the test instead of stalling it.
#include "tests/fuzz/fuzz_target.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <unistd.h>
#include <vector>

namespace {

constexpr unsigned kSecondsPerInput = 10;

int replay(const std::filesystem::path& file) {
    std::cout << "replaying " << file.string() << std::endl;  // named before a crash or hang
    alarm(kSecondsPerInput);
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail()) {
        std::cerr << "cannot read " << file << '\n';
        return 1;
    }
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    alarm(0);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);
    int failures = 0, inputs = 0;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path path(argv[i]);
        if (std::filesystem::is_directory(path)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(path))
                if (entry.is_regular_file()) {
                    failures += replay(entry.path());
                    ++inputs;
                }
        } else {
            failures += replay(path);
            ++inputs;
        }
    }
    std::cout << "replayed " << inputs << " inputs\n";
    return failures == 0 && inputs > 0 ? 0 : 1;
}
