// Runs the avcosim executable as a separate process, as a user would, capturing exit code,
// standard output and standard error.
#pragma once

#include <filesystem>
#include <string>

namespace avcosim::master::testing {

struct CommandResult {
    int exitCode = -1;
    std::string out, err;
};

// arguments are appended to the executable's path as they are (quote them yourself).
CommandResult runAvcosim(const std::string& arguments, const std::filesystem::path& workFolder);

// A fresh folder under the system's temporary directory, removed by the destructor.
class TempFolder {
public:
    explicit TempFolder(const std::string& label);
    ~TempFolder();
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace avcosim::master::testing
