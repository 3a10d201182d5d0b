// What every fuzz target defines (libFuzzer's interface) and the scratch files they hand their
// input through: the parsers under test read files, as they do in use.
//
// Each target's contract: every input either parses or is refused with the exception type the
// parser documents; anything else (a crash, another exception, a hang, a leak, memory beyond
// libFuzzer's limit) is a finding, and the input that found it goes to regressions/<target>/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Optional: set-up before the first input (libFuzzer calls it when defined, and so does replay_main).
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace avcosim::fuzz {

// A folder of this process's own (created on first use, removed at exit).
const std::filesystem::path& scratchFolder();

// Writes the input to scratchFolder()/name and returns that path.
std::filesystem::path writeScratchFile(std::string_view name, const std::uint8_t* data, std::size_t size);

}  // namespace avcosim::fuzz
