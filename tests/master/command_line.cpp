#include "tests/master/command_line.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace avcosim::master::testing {

namespace {
std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

CommandResult runAvcosim(const std::string& arguments, const std::filesystem::path& workFolder) {
    const auto out = workFolder / "stdout.txt";
    const auto err = workFolder / "stderr.txt";
    const std::string command = "cd '" + workFolder.string() + "' && '" AVCOSIM_EXECUTABLE "' " + arguments +
                                " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

TempFolder::TempFolder(const std::string& label)
    : path_(std::filesystem::temp_directory_path() /
            ("avcosim_" + label + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempFolder::~TempFolder() { std::filesystem::remove_all(path_); }

}  // namespace avcosim::master::testing
