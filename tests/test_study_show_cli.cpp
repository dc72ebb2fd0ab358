// `whipple study show DIR --run K --animation FILE.html`: run K of a study run again from the
// description in its database, its row the database's bit for bit, and its page written from
// that very run; a row that the rerun does not reproduce exits with status 3 and one line, with
// no page; a run the study does not have, or --animation of a start the study refused (no
// samples), is refused with status 2 and one line.
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "whipple/study/study_database.hpp"

namespace whipple::test {
namespace {

using study::StudyDatabase;

class StudyShow : public CommandTest {
 protected:
  void SetUp() override {
    CommandTest::SetUp();
    study_ = (dir_ / "study").string();
    // Two runs at the section 8 speed, one upright and one pushed: a second of each.
    const CommandRun run = whipple("study --speed 4.6 --lean-rate 0,0.5 --max-duration 1 --no-plot --output " + study_);
    ASSERT_EQ(run.status, 0) << run.err;
  }

  /// The JSON data of the page at `path` (docs/animation.md, "The page's data").
  static nlohmann::json page_data(const fs::path& path) {
    const std::string html = read_file(path);
    const std::string open = "<script type=\"application/json\" id=\"whipple-run\">";
    const std::size_t start = html.find(open);
    EXPECT_NE(start, std::string::npos);
    if (start == std::string::npos) return {};
    const std::size_t from = start + open.size();
    return nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
  }

  std::string study_;
};

TEST_F(StudyShow, TheRerunIsTheRowAndItsPageIsThatRun) {
  const fs::path page = dir_ / "run1.html";
  const CommandRun run = whipple("study show " + study_ + " --run 1 --animation " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("reproduced bit for bit"), std::string::npos) << run.out;
  const study::RunRecord row = StudyDatabase::open(study_).runs().at(1);
  const nlohmann::json data = page_data(page);
  EXPECT_EQ(data.at("bicycle"), row.bicycle);
  // nlohmann writes the shortest text that reads back as the same double: exact.
  EXPECT_EQ(data.at("status").at("t_end").get<double>(), row.end_time);
  const CommandRun check = whipple("study show " + study_ + " --run 0");
  EXPECT_EQ(check.status, 0) << check.err;
}

TEST_F(StudyShow, ARowTheRerunDoesNotReproduceExitsThreeWithNoPage) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(StudyDatabase::file_in(study_).c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, "UPDATE runs SET final_lean = final_lean + 1e-9 WHERE run = 1", nullptr, nullptr, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
  const fs::path page = dir_ / "run1.html";
  const CommandRun run = whipple("study show " + study_ + " --run 1 --animation " + page.string());
  EXPECT_EQ(run.status, 3);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "stderr is not one line: " << run.err;
  EXPECT_NE(run.err.find("differs"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(StudyShow, ARunTheStudyDoesNotHaveIsRefusedWithOneLine) {
  const std::string page = (dir_ / "page.html").string();
  for (const std::string& arguments :
       {"study show " + study_ + " --run 2 --animation " + page, "study show " + study_ + " --run -1",
        "study show " + study_, "study show " + (dir_ / "none").string() + " --run 0",
        "study show " + study_ + " --run 0 --animation " + (dir_ / "no-such-folder" / "p.html").string()}) {
    expect_bad_input(arguments);
  }
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(StudyShow, ARefusedStartIsReproducedButHasNoPage) {
  // A steer of 1.6 rad lifts the rear wheel at t = 0: the study records the run "refused".
  const std::string refused = (dir_ / "refused").string();
  ASSERT_EQ(whipple("study --speed 4.6 --steer 0,1.6 --max-duration 1 --no-plot --output " + refused).status, 0);
  const CommandRun check = whipple("study show " + refused + " --run 1");
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.out.find("refused"), std::string::npos) << check.out;
  const fs::path page = dir_ / "page.html";
  expect_bad_input("study show " + refused + " --run 1 --animation " + page.string());
  EXPECT_NE(whipple("study show " + refused + " --run 1 --animation " + page.string()).err.find("no samples"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(page));
}

}  // namespace
}  // namespace whipple::test
