// `avcosim campaign` end to end, as processes: 3 plants (18 cases) of 2 s each.
//  - one process and `mpirun -np 2` write the same campaign.json, and so do one thread and two;
//  - a campaign killed (SIGKILL) after a few cases, a two-process one whose ranks were killed,
//    resumed in one process, or one whose results file lost its end, resumed, gives the
//    campaign.json of the campaign run in one go;
//  - a case whose unit cannot be loaded is recorded with its error, and the others still run.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kCampaign{AVCOSIM_EXE, "campaign", "--samples", "3", "--stop-time", "2", "--seed", "5"};

fs::path testFolder() {
    const auto folder = fs::temp_directory_path() /
                        ("avcosim_campaign_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

std::vector<std::string> with(std::vector<std::string> command, const std::vector<std::string>& more) {
    command.insert(command.end(), more.begin(), more.end());
    return command;
}

pid_t start(const std::vector<std::string>& command) {
    std::vector<char*> argv;
    for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
    return pid;
}

// The exit code, or -signal.
int wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int run(const std::vector<std::string>& command) { return wait(start(command)); }

// The process's children (Linux: /proc/<pid>/task/<pid>/children).
std::vector<pid_t> childrenOf(pid_t pid) {
    const std::string id = std::to_string(pid);
    std::ifstream in("/proc/" + id + "/task/" + id + "/children");
    std::vector<pid_t> children;
    for (pid_t child = 0; in >> child;) children.push_back(child);
    return children;
}

std::string text(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t lines(const fs::path& file) {
    std::ifstream in(file);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) n += !line.empty();
    return n;
}

// The campaign run in one go, in one process.
std::string reference(const fs::path& folder) {
    EXPECT_EQ(run(with(kCampaign, {"--output", (folder / "reference").string()})), 0);
    return text(folder / "reference" / "campaign.json");
}

TEST(CampaignRuns, OneProcessAndTwoWriteTheSameCampaign) {
    const auto folder = testFolder();
    const std::string one = reference(folder);
    ASSERT_FALSE(one.empty());
    ASSERT_EQ(run(with({MPIEXEC, "-np", "2", "--oversubscribe", "--allow-run-as-root"},
                       with(kCampaign, {"--output", (folder / "two").string()}))),
              0);
    // Both ranks ran cases.
    EXPECT_GT(lines(folder / "two" / "cases-0.jsonl"), 0u);
    EXPECT_GT(lines(folder / "two" / "cases-1.jsonl"), 0u);
    EXPECT_EQ(text(folder / "two" / "campaign.json"), one);
    fs::remove_all(folder);
}

TEST(CampaignRuns, OneThreadAndTwoWriteTheSameCampaign) {
    const auto folder = testFolder();
    const std::string one = reference(folder);
    ASSERT_FALSE(one.empty());
    ASSERT_EQ(run(with(kCampaign, {"--threads", "2", "--output", (folder / "threads").string()})), 0);
    EXPECT_EQ(text(folder / "threads" / "campaign.json"), one);
    fs::remove_all(folder);
}

TEST(CampaignRuns, ResumingAfterAKillGivesTheSameCampaign) {
    const auto folder = testFolder();
    const std::string once = reference(folder);
    const auto killed = folder / "killed";
    const pid_t pid = start(with(kCampaign, {"--output", killed.string()}));
    ASSERT_GT(pid, 0);
    // Kill it once three cases are recorded (of 18, about 80 ms each here).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (lines(killed / "cases-0.jsonl") < 3 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    EXPECT_EQ(wait(pid), -SIGKILL);
    ASSERT_FALSE(fs::exists(killed / "campaign.json")) << "the campaign ended before it was killed";
    const std::size_t before = lines(killed / "cases-0.jsonl");
    EXPECT_LT(before, 18u);
    ASSERT_EQ(run(with(kCampaign, {"--output", killed.string(), "--resume"})), 0);
    EXPECT_EQ(text(killed / "campaign.json"), once);
    // The resumed run ran only what was missing.
    EXPECT_EQ(lines(killed / "cases-0.jsonl"), 18u);
    fs::remove_all(folder);
}

TEST(CampaignRuns, ResumingInOneProcessAfterBothRanksOfATwoProcessRunWereKilledGivesTheSameCampaign) {
    const auto folder = testFolder();
    const std::string once = reference(folder);
    const auto stopped = folder / "stopped";
    const pid_t mpirun = start(with({MPIEXEC, "-np", "2", "--oversubscribe", "--allow-run-as-root"},
                                    with(kCampaign, {"--output", stopped.string()})));
    ASSERT_GT(mpirun, 0);
    const auto recorded = [&] { return lines(stopped / "cases-0.jsonl") + lines(stopped / "cases-1.jsonl"); };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (recorded() < 4 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // SIGKILL to both ranks (mpirun's children) at once, then to mpirun: no rank writes after it.
    const std::vector<pid_t> ranks = childrenOf(mpirun);
    EXPECT_EQ(ranks.size(), 2u);
    for (const pid_t rank : ranks) kill(rank, SIGKILL);
    kill(mpirun, SIGKILL);
    wait(mpirun);
    ASSERT_FALSE(fs::exists(stopped / "campaign.json")) << "the campaign ended before it was killed";
    EXPECT_LT(recorded(), 18u);
    ASSERT_EQ(run(with(kCampaign, {"--output", stopped.string(), "--resume"})), 0);
    EXPECT_EQ(text(stopped / "campaign.json"), once);
    fs::remove_all(folder);
}

TEST(CampaignRuns, ResumingAfterATruncatedResultsFileGivesTheSameCampaign) {
    const auto folder = testFolder();
    const std::string once = reference(folder);
    const auto results = folder / "reference" / "cases-0.jsonl";
    // Keep the first 7 lines and half of the 8th, as a kill during a write leaves it.
    std::string kept;
    {
        std::ifstream in(results);
        std::string line;
        for (int i = 0; i < 7 && std::getline(in, line); ++i) kept += line + "\n";
        std::getline(in, line);
        kept += line.substr(0, line.size() / 2);
    }
    std::ofstream(results, std::ios::trunc) << kept;
    fs::remove(folder / "reference" / "campaign.json");
    ASSERT_EQ(run(with(kCampaign, {"--output", (folder / "reference").string(), "--resume"})), 0);
    EXPECT_EQ(text(folder / "reference" / "campaign.json"), once);
    fs::remove_all(folder);
}

TEST(CampaignRuns, ACaseThatFailsIsRecordedWithItsErrorAndTheOthersRun) {
    const auto folder = testFolder();
    // The packed units, with the RLS unit replaced by a file that is no FMU.
    const auto units = folder / "fmus";
    fs::create_directories(units);
    for (const auto& entry : fs::directory_iterator(AVCOSIM_FMU_DIR))
        if (entry.path().extension() == ".fmu") fs::create_symlink(entry.path(), units / entry.path().filename());
    fs::remove(units / "RlsFeedforwardController.fmu");
    std::ofstream(units / "RlsFeedforwardController.fmu") << "not a zip archive";
    ASSERT_EQ(setenv("AVCOSIM_FMU_DIR", units.c_str(), 1), 0);
    const int code = run(with(kCampaign, {"--output", (folder / "broken").string()}));
    unsetenv("AVCOSIM_FMU_DIR");
    ASSERT_EQ(code, 0);
    const auto campaign = nlohmann::json::parse(text(folder / "broken" / "campaign.json"));
    ASSERT_EQ(campaign.at("cases").size(), 18u);
    for (const auto& c : campaign.at("cases")) {
        if (c.at("controller") == "rls") {
            EXPECT_EQ(c.at("status"), "failed") << c.dump();
            EXPECT_NE(c.at("message").get<std::string>().find("RlsFeedforwardController"), std::string::npos)
                << c.dump();
        } else {
            EXPECT_EQ(c.at("status"), "stable") << c.dump();
        }
    }
    for (const auto& s : campaign.at("statistics")) {
        if (s.at("controller") == "rls") {
            EXPECT_EQ(s.at("failed"), 3);
        }
    }
    fs::remove_all(folder);
}

}  // namespace
