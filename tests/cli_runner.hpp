// Shared by the command-line tests: runs the `whipple` executable (WHIPPLE_EXECUTABLE) in a
// per-test temporary folder and captures its exit status, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace whipple::test {

namespace fs = std::filesystem;

struct CommandRun {
  int status;
  std::string out;
  std::string err;
};

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("whipple_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandRun whipple(const std::string& arguments) const {
    const std::string command = std::string(WHIPPLE_EXECUTABLE) + " " + arguments + " >" + (dir_ / "out").string() +
                                " 2>" + (dir_ / "err").string();
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(dir_ / "out"), read_file(dir_ / "err")};
  }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  void expect_bad_input(const std::string& arguments) const {
    const CommandRun run = whipple(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_TRUE(run.out.empty()) << arguments << "\nstdout: " << run.out;
    ASSERT_FALSE(run.err.empty()) << arguments;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << arguments << "\nstderr is not one line: " << run.err;
  }

  /// `arguments` refused with status 2 and one line naming `named`, `output` not written.
  void expect_refused(const std::string& arguments, const std::string& named, const fs::path& output) const {
    const CommandRun run = whipple(arguments);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    ASSERT_FALSE(run.err.empty());
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "stderr is not one line: " << run.err;
    EXPECT_NE(run.err.find(named), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(output));
  }

  fs::path dir_;
};

inline nlohmann::json parse(const CommandRun& run) {
  EXPECT_EQ(run.status, 0) << run.err;
  return nlohmann::json::parse(run.out);
}

#ifdef WHIPPLE_TEST_PYTHON
/// A CommandTest whose `whipple` draws its figures and videos with the configured Python
/// (WHIPPLE_PYTHON: the first python3 on PATH may lack matplotlib).
class PythonCommandTest : public CommandTest {
 protected:
  void SetUp() override {
    CommandTest::SetUp();
    ::setenv("WHIPPLE_PYTHON", WHIPPLE_TEST_PYTHON, 1);
  }
  void TearDown() override {
    ::unsetenv("WHIPPLE_PYTHON");
    CommandTest::TearDown();
  }
};
#endif

}  // namespace whipple::test
